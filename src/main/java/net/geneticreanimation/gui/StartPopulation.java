package net.geneticreanimation.gui;

import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.evolution.Genome;

/**
 * A population read from a file for the next run to start from. The bytes are the file's as
 * read, kept for the run folder's copy; shared, not copied: read them only.
 */
record StartPopulation(Path file, List<Genome> genomes, byte[] bytes) {
    StartPopulation {
        genomes = List.copyOf(genomes);
    }

    /** Why the next run of {@code config} cannot start from these genomes (their length), or null. */
    String whyNotFor(net.geneticreanimation.io.RunConfig config) {
        int length = genomes.get(0).length();
        return length == config.genomeLength() ? null : file + " holds genomes of " + length
                + " weights, but the settings need " + config.genomeLength() + " (" + config.brainSettings() + ")";
    }
}
