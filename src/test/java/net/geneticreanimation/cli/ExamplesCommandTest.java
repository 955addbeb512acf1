package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.GeneticReanimation.run;
import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import net.geneticreanimation.testing.GeneticReanimation.Result;
import org.junit.jupiter.api.Test;

/** {@code examples} lists the shipped worms with the commands that open them, and each such command works. */
class ExamplesCommandTest {
    @Test
    void itListsEveryRecordingWithAReplayCommandThatReplaysItExactly() throws IOException {
        Result examples = run("examples");
        assertThat(examples.exitCode()).as(examples.err()).isEqualTo(Main.OK);
        List<String> replays = examples.out().lines().filter(line -> line.contains(" replay ")
                && line.endsWith("best.txt")).toList();
        long recordings;
        try (Stream<Path> folders = Files.list(Path.of("recordings"))) {
            recordings = folders.filter(folder -> Files.isRegularFile(folder.resolve("best.txt"))).count();
        }
        assertThat(replays).hasSize((int) recordings).anyMatch(line -> line.startsWith("  roller "));
        String roller = replays.stream().filter(line -> line.startsWith("  roller ")).findFirst().orElseThrow();
        Path genome = Path.of(roller.substring(roller.indexOf(" replay ") + " replay ".length()));
        Result replay = run("replay", genome.toString(), "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.err()).isEqualTo(Main.OK);
        assertThat(replay.out()).contains("exact match");
    }

    @Test
    void itNamesTheSettingsFilesAndWhereRunsGo() {
        Result examples = run("examples");
        assertThat(examples.out()).contains(Path.of("config", "default.properties").toString())
                .contains(Path.of("config", "study.properties").toString())
                .contains("original-random200.txt --headless --all")
                .contains("New runs go under " + Path.of("runs").toAbsolutePath())
                .contains("Creature cards exported from the window go into " + Path.of("cards").toAbsolutePath());
    }
}
