package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.RunConfig;
import org.junit.jupiter.api.Test;

/** The file name a GIF is offered under. */
class GifNameTest {
    private static final Genome GENOME = new Genome(new double[25]);

    @Test
    void aGenerationsGifIsNamedAfterItsRunAndGeneration() {
        Replayable replayed = new Replayable("seed4: generation 12, best", new RunIdentity(3, Path.of("runs/seed4")), 12,
                GENOME, 1, RunConfig.defaults());
        assertThat(PictureActions.gifName(replayed)).isEqualTo("seed4-generation-12.gif");
    }

    @Test
    void aGenomeFromAFileIsNamedAfterItsCaption() {
        Replayable replayed = new Replayable("tumbler/best.txt #0", null, -1, GENOME, 1, RunConfig.defaults());
        assertThat(PictureActions.gifName(replayed)).isEqualTo("tumbler-best-0.gif");
    }
}
