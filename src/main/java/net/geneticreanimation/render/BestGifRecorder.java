package net.geneticreanimation.render;

import java.io.IOException;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.run.EvolutionRun;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * Records the best of each finished generation as {@code best-<g>.gif} in the run folder, as
 * the original recorded each generation's best to a movie, then passes every event on to
 * another observer. The replay is simulated again with the run's settings, on the run's
 * thread, before the generation's files are written (a stop at any moment leaves every complete
 * generation with its GIF, and a resumed run ends with every GIF): recording adds about a
 * replay's simulation plus its encoding to each generation and never changes results.
 *
 * <p>Not thread-safe; used by the one thread that drives the run.
 */
public final class BestGifRecorder implements EvolutionRun.Observer {
    private final RunConfig config;
    private final RunFolder folder;
    private final EvolutionRun.Observer next;

    public BestGifRecorder(RunConfig config, RunFolder folder, EvolutionRun.Observer next) {
        this.config = config;
        this.folder = folder;
        this.next = next;
    }

    @Override
    public void generationStarted(int number, int evaluations) {
        next.generationStarted(number, evaluations);
    }

    @Override
    public void evaluated(int done) {
        next.evaluated(done);
    }

    /** Writes the GIF before the generation's files, so that every complete generation has its GIF. */
    @Override
    public void generationEvaluated(Generation generation) throws IOException, InterruptedException {
        Individual best = generation.best();
        ReplayTrack track = new ReplayTrack("generation " + generation.number() + ", best", best.genome(),
                config.physics(), config.blueprint(), config.lifespan(), best.fitness());
        ReplayGif.write(track, folder.bestGifFile(generation.number()));
        next.generationEvaluated(generation);
    }

    @Override
    public void generationDone(Generation generation) {
        next.generationDone(generation);
    }
}
