package net.geneticreanimation.cli;

import static net.geneticreanimation.testing.Folders.assertIdentical;
import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.testing.GeneticReanimation;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Runs that evolve the body with the brain, through the real command line. */
class EvolveBodyTest {
    private static final SmallRuns.Evolve RUN = SmallRuns.evolve("--body", "worm", "--evolve-body", "true", "--seed",
            "1", "--generations", "5", "--population", "8", "--lifespan", "600", "--mutation-rate", "0.1");

    @TempDir
    Path temp;

    @Test
    void oneAndTwoThreadsGiveTheSameFolderAndTheBestReplaysExactly() {
        Path one = RUN.and("--threads", "1").into(temp.resolve("one"));
        Path two = RUN.and("--threads", "2").into(temp.resolve("two"));
        assertIdentical(one, two);

        GeneticReanimation.Result replay = GeneticReanimation.run("replay", one.resolve("best-4.txt").toString(),
                "--headless", "--check");
        assertThat(replay.exitCode()).as(replay.err()).isZero();
        assertThat(replay.out()).contains("exact match");
    }

    @Test
    void populationFilesSayHowManyBodyGenesFollowTheWeights() throws Exception {
        Path folder = RUN.into(temp.resolve("run"));
        List<String> lines = Files.readAllLines(folder.resolve("generation-0.txt"));
        assertThat(lines.get(3)).isEqualTo("#   bodyGenes 14");
        assertThat(lines.get(5)).isEqualTo(Integer.toString(25 + 14));
        assertThat(Files.readString(folder.resolve("run.properties"))).contains("evolve-body=true\n");
    }

    @Test
    void theIndividualsOfOneRunHaveBodiesOfTheirOwn() throws Exception {
        Path folder = RUN.into(temp.resolve("run"));
        RunConfig config = ResumePoint.settings(folder);
        List<BodyDefinition> bodies = PopulationFile.read(folder.resolve("generation-4.txt"), config).stream()
                .map(entry -> config.blueprint().expressedIn(entry.genome().genes()).body()).distinct().toList();
        assertThat(bodies.size()).isGreaterThan(1);
        assertThat(bodies).doesNotContain(BodyDefinition.WORM);
    }

    @Test
    void replaysShowEachIndividualsOwnBody() throws Exception {
        Path folder = RUN.into(temp.resolve("run"));
        RunConfig config = ResumePoint.settings(folder);
        List<PopulationFile.Entry> entries = PopulationFile.read(folder.resolve("generation-4.txt"), config);
        List<BodyDefinition> shown = new java.util.ArrayList<>();
        for (PopulationFile.Entry entry : entries.subList(0, 3)) {
            net.geneticreanimation.sim.ReplayTrack track = new net.geneticreanimation.sim.ReplayTrack("test",
                    entry.genome(), config.physics(), config.blueprint(), config.lifespan(), entry.recordedFitness());
            track.simulate();
            assertThat(track.finalScore().fitness()).isEqualTo(entry.recordedFitness());
            BodyDefinition own = config.blueprint().expressedIn(entry.genome().genes()).body();
            assertThat(track.frame(0).body()).isEqualTo(own);
            shown.add(own);
        }
        assertThat(shown.stream().distinct().count()).as("three individuals, their own bodies").isGreaterThan(1);
        for (PopulationFile.Entry entry : entries) {
            // A worm's grown body has no feet, however its segments came to lie: the starting body's parts are named.
            assertThat(net.geneticreanimation.sim.Motion.of(entry.genome(), config.physics(), config.blueprint(),
                    config.lifespan()).gait()).isNotIn("walking", "hopping");
        }

        // A GIF with the brain beside the world: the brain is drawn from the weights alone.
        PopulationFile.Entry best = entries.get(0);
        net.geneticreanimation.sim.ReplayTrack track = new net.geneticreanimation.sim.ReplayTrack("best", best.genome(),
                config.physics(), config.blueprint(), config.lifespan(), best.recordedFitness());
        track.simulate();
        Path gif = temp.resolve("brain.gif");
        int frames = net.geneticreanimation.render.ReplayGif.write(track, new net.geneticreanimation.render.ReplayGif
                .Options(1, List.of(), net.geneticreanimation.render.NodeRoles.of(config.blueprint())), gif);
        assertThat(frames).isGreaterThan(1);
        assertThat(Files.size(gif)).isGreaterThan(1000);

        GeneticReanimation.Result all = GeneticReanimation.run("replay", folder.resolve("generation-4.txt").toString(),
                "--headless", "--all", "--check");
        assertThat(all.exitCode()).as(all.err()).isZero();
    }

    @Test
    void aBodyGenomeIsRefusedUnderFixedBodySettingsWithFileAndLine() {
        Path folder = RUN.into(temp.resolve("run"));
        GeneticReanimation.Result replay = GeneticReanimation.run("evolve", "--from",
                folder.resolve("generation-4.txt").toString(), "--out", temp.resolve("fixed").toString());
        assertThat(replay.exitCode()).isEqualTo(2);
        assertThat(replay.err()).contains("generation-4.txt:4: holds 14 body genes (an evolve-body run's)")
                .doesNotContain("Exception");
    }

    @Test
    void theOriginalsPopulationFilesStillRead() {
        GeneticReanimation.Result replay = GeneticReanimation.run("evolve", "--evolve-body", "true",
                "--from", "recordings/roller/best.txt", "--out", temp.resolve("x").toString());
        assertThat(replay.exitCode()).isEqualTo(2);
        assertThat(replay.err()).contains("best.txt").contains("holds no body genes, but these settings evolve the "
                + "body and need 14 after the weights");
    }
}
