package net.geneticreanimation.gui;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.stream.Stream;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.CreatureCard;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.render.BodySheet;

/**
 * One creature of the gallery: a shipped recording or a card of the user's, with what its tile
 * says (name, body, task, fitness) and what a click replays. Reading the shelves and drawing
 * thumbnails are slow enough to keep off the Event Dispatch Thread; nothing here is Swing.
 * Immutable.
 *
 * @param name    its name: a card's own, a recording's folder
 * @param shipped whether it is one of the shipped recordings (else a card of the user's)
 * @param saved   what a click replays, with its settings
 */
record GalleryEntry(String name, boolean shipped, SavedGenome saved) {
    /** The file best.txt of each shipped recording's folder. */
    static final String RECORDING = "best.txt";

    /** The shelves as read: the entries in order (recordings, then cards, each by file name), and the problems of files that could not be read. */
    record Shelves(List<GalleryEntry> entries, List<String> problems) {
        Shelves {
            entries = List.copyOf(entries);
            problems = List.copyOf(problems);
        }
    }

    /** Reads every recording in {@code recordings} (if there is such a folder) and every card in {@code cards}. */
    static Shelves read(Optional<Path> recordings, Path cards) {
        List<GalleryEntry> entries = new ArrayList<>();
        List<String> problems = new ArrayList<>();
        if (recordings.isPresent()) {
            for (Path folder : sorted(recordings.get())) {
                Path best = folder.resolve(RECORDING);
                if (Files.isRegularFile(best)) {
                    try {
                        SavedGenome saved = SavedGenome.load(best, Optional.empty(), Optional.empty());
                        entries.add(new GalleryEntry(CreatureCard.suggestedName(saved), true, saved));
                    } catch (InputFileException | InvalidSettingException e) {
                        problems.add(e.getMessage());
                    }
                }
            }
        }
        for (Path file : sorted(cards)) {
            if (CreatureCard.isCard(file)) {
                try {
                    CreatureCard card = CreatureCard.read(file);
                    entries.add(new GalleryEntry(card.name(), false, card.saved(file)));
                } catch (InputFileException | InvalidSettingException e) {
                    problems.add(e.getMessage());
                }
            }
        }
        return new Shelves(entries, problems);
    }

    private static List<Path> sorted(Path folder) {
        if (!Files.isDirectory(folder)) {
            return List.of();
        }
        try (Stream<Path> all = Files.list(folder)) {
            return all.sorted().toList();
        } catch (IOException e) {
            return List.of();
        }
    }

    /** The body it starts its life with (an evolve-body individual's own). */
    BodyDefinition body() {
        return saved.config().blueprint().expressedIn(saved.genome().genes()).body();
    }

    /** What it was evolved for. */
    String task() {
        return saved.config().physics().task().key();
    }

    /** Its recorded fitness, in the chart's words. */
    String fitness() {
        double fitness = saved.recordedFitness();
        return Double.isNaN(fitness) ? "not recorded" : String.format(java.util.Locale.ROOT, "%.1f %s", fitness,
                saved.config().physics().task().unit());
    }

    /** Its thumbnail: its body at rest, the body it started from faint behind an evolved one. Slow: not on the EDT. */
    BufferedImage thumbnail() {
        return BodySheet.draw(saved.config().blueprint().body(), List.of(body()), List.of(body().name()));
    }
}
