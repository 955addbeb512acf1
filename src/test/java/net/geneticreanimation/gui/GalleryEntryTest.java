package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import java.util.stream.Stream;
import net.geneticreanimation.io.CreatureCard;
import net.geneticreanimation.io.SavedGenome;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The gallery's shelves without a window: the shipped recordings, then the user's cards, and what could not be read. */
class GalleryEntryTest {
    private static final Path RECORDINGS = Path.of("recordings");

    @TempDir
    Path cards;

    @Test
    void theRecordingsComeFirstThenTheCardsByFileNameAndABrokenCardIsNamedNotShown() throws Exception {
        SavedGenome biped = SavedGenome.load(RECORDINGS.resolve("biped").resolve("best.txt"), Optional.empty(),
                Optional.empty());
        new CreatureCard("Zed", "", biped.config(), biped.genome(), biped.recordedFitness())
                .write(cards.resolve("a.creature"), "test");
        Files.writeString(cards.resolve("b.creature"), "card=1\n");
        Files.writeString(cards.resolve("notes.txt"), "not a card\n");
        long recordings;
        try (Stream<Path> all = Files.list(RECORDINGS)) {
            recordings = all.filter(folder -> Files.isRegularFile(folder.resolve("best.txt"))).count();
        }

        GalleryEntry.Shelves shelves = GalleryEntry.read(Optional.of(RECORDINGS), cards);

        assertThat(shelves.entries()).hasSize((int) recordings + 1);
        assertThat(shelves.entries().get(0).name()).isEqualTo("biped");
        assertThat(shelves.entries().subList(0, (int) recordings)).allMatch(GalleryEntry::shipped);
        GalleryEntry card = shelves.entries().get((int) recordings);
        assertThat(card.shipped()).isFalse();
        assertThat(card.name()).isEqualTo("Zed");
        assertThat(card.body().name()).isEqualTo("biped");
        assertThat(card.task()).isEqualTo("distance");
        assertThat(card.fitness()).isEqualTo(String.format(java.util.Locale.ROOT, "%.1f px", biped.recordedFitness()));
        assertThat(card.saved().genome()).isEqualTo(biped.genome());
        assertThat(shelves.problems()).singleElement().asString().startsWith(cards.resolve("b.creature") + ":");
    }

    @Test
    void noRecordingsAndAMissingCardsFolderMakeAnEmptyGallery() {
        GalleryEntry.Shelves shelves = GalleryEntry.read(Optional.empty(), cards.resolve("none"));

        assertThat(shelves.entries()).isEmpty();
        assertThat(shelves.problems()).isEmpty();
    }

    @Test
    void anEvolvedBodysThumbnailIsItsOwnBodyNotTheOneItStartedFrom() throws Exception {
        GalleryEntry evolved = GalleryEntry.read(Optional.of(RECORDINGS), cards).entries().stream()
                .filter(e -> e.name().equals("evolved-quadruped")).findFirst().orElseThrow();

        BufferedImage thumbnail = evolved.thumbnail();

        var start = evolved.saved().config().blueprint().body();
        BufferedImage ofTheStart = net.geneticreanimation.render.BodySheet.draw(start, java.util.List.of(start),
                java.util.List.of(start.name()));
        assertThat(evolved.body()).isNotEqualTo(start);
        assertThat(differentPixels(thumbnail, ofTheStart)).isPositive();
    }

    private static int differentPixels(BufferedImage a, BufferedImage b) {
        int different = Math.abs(a.getHeight() - b.getHeight()) * a.getWidth();
        for (int y = 0; y < Math.min(a.getHeight(), b.getHeight()); y++) {
            for (int x = 0; x < Math.min(a.getWidth(), b.getWidth()); x++) {
                different += a.getRGB(x, y) != b.getRGB(x, y) ? 1 : 0;
            }
        }
        return different;
    }
}
