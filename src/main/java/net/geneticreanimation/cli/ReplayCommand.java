package net.geneticreanimation.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.Optional;
import java.util.concurrent.Callable;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.gui.ReplayGif;
import net.geneticreanimation.gui.ReplayTrack;
import net.geneticreanimation.gui.RunHistory;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.sim.Gait;
import net.geneticreanimation.sim.Trial;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code replay}: simulate a saved genome again and compare with the fitness it was recorded with. */
@Command(name = "replay", mixinStandardHelpOptions = true, versionProvider = Version.class,
        description = {"Re-simulate a saved genome: a best-<g>.txt genome file, or one individual of a "
                + "population file (the fittest by default). Settings come from the run.properties "
                + "beside the file, else the built-in defaults; --config overrides either.",
                "Opens the viewer window on it, unless --headless or --gif is given."})
public final class ReplayCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Parameters(index = "0", paramLabel = "FILE", description = "Genome or population file; or a run folder, to"
            + " show its whole history in the window (writing nothing).")
    Path file;

    @Option(names = "--index", paramLabel = "I",
            description = "Which individual of a population file, from 0 (default: the fittest recorded).")
    Integer index;

    @Option(names = "--config", paramLabel = "FILE", description = "Settings file overriding run.properties or the defaults.")
    Path config;

    @Option(names = "--headless", description = "Simulate without a window and print recomputed and recorded fitness.")
    boolean headless;

    @Option(names = "--check", description = "With --headless or --gif: exit 1 unless the recomputed fitness equals the recorded one exactly.")
    boolean check;

    @Option(names = "--trace", paramLabel = "CSV",
            description = "With --headless: write every step's segment positions (original pixels, y down) and angles to CSV.")
    Path trace;

    @Option(names = "--gif", paramLabel = "OUT.gif",
            description = "Record the replay to a looping animated GIF at the 1x pace, with no window (no display needed), and print the fitness as --headless does.")
    Path gif;

    @Override
    public Integer call() throws Exception {
        if (index != null && index < 0) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--index must be at least 0, was " + index);
        }
        if (check && !headless && gif == null) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--check needs --headless or --gif");
        }
        if (trace != null && !headless) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--trace needs --headless");
        }
        if (java.nio.file.Files.isDirectory(file)) {
            if (headless || gif != null || index != null || config != null) {
                throw new CommandLine.ParameterException(spec.commandLine(), file + " is a run folder: --headless,"
                        + " --gif, --index and --config take one of its genome files, e.g. " + file.resolve(
                        net.geneticreanimation.io.RunFolder.bestFileName(0)));
            }
            return GuiCommand.openRun(spec, RunHistory.read(file));
        }
        SavedGenome saved = SavedGenome.load(file, Optional.ofNullable(index), Optional.ofNullable(config));
        if (gif != null) {
            return report(saved, recordGif(saved), null);
        }
        if (!headless) {
            return GuiCommand.openWindow(spec, saved);
        }
        Trial trial = new Trial(saved.genome(), saved.config().physics(), saved.config().blueprint());
        Gait gait = new Gait(saved.config().blueprint().body());
        StringBuilder csv = trace == null ? null : new StringBuilder(traceHeader(saved.config().blueprint().body().segments()));
        while (trial.steps() < saved.config().lifespan() && trial.advance(1) == 1) {
            Pose pose = trial.pose();
            gait.observe(pose);
            if (csv != null) {
                appendTraceLine(csv, trial.steps(), trial.score().fitness(), pose);
            }
        }
        if (csv != null) {
            AtomicFiles.write(trace, csv.toString());
        }
        return report(saved, trial.score(), gait);
    }

    private static String traceHeader(int segments) {
        StringBuilder header = new StringBuilder("step,fitness");
        for (int i = 0; i < segments; i++) {
            header.append(",x").append(i).append(",y").append(i).append(",angle").append(i);
        }
        return header.append('\n').toString();
    }

    private static void appendTraceLine(StringBuilder csv, int step, double fitness, Pose pose) {
        csv.append(step).append(',').append(fitness);
        for (int i = 0; i < pose.segments(); i++) {
            csv.append(',').append(pose.x(i)).append(',').append(pose.y(i)).append(',').append(pose.angle(i));
        }
        csv.append('\n');
    }

    private Score recordGif(SavedGenome saved) throws IOException, InterruptedException {
        if (saved.config().lifespan() > ReplayTrack.MAX_STEPS) {
            throw new CommandLine.ParameterException(spec.commandLine(), "a life span of " + saved.config().lifespan()
                    + " steps is too long to record; at most " + ReplayTrack.MAX_STEPS);
        }
        ReplayTrack track = ReplayTrack.of(saved);
        int frames = ReplayGif.write(track, gif);
        spec.commandLine().getOut().printf(java.util.Locale.ROOT, "wrote %s (%d frames)%n", gif, frames);
        return track.finalScore();
    }

    /** Prints recomputed and recorded fitness (and the gait, when {@code gait} is not null). */
    private int report(SavedGenome saved, Score score, Gait gait) {
        PrintWriter out = spec.commandLine().getOut();
        double recorded = saved.recordedFitness();
        boolean match = Double.compare(score.fitness(), recorded) == 0;
        out.printf("%s #%d (settings: %s, %d steps)%n", saved.file(), saved.index(), saved.settingsSource(),
                saved.config().lifespan());
        out.println("  recomputed fitness: " + score.fitness() + (score.failed() ? " (simulation failed)" : ""));
        out.println("  recorded fitness:   " + recorded);
        if (gait != null) {
            out.println("  gait: " + gait);
        }
        if (match) {
            out.println("  exact match");
        } else if (Double.isNaN(recorded)) {
            out.println("  no recorded fitness to compare with");
        } else {
            out.println("  MISMATCH: differs by " + (score.fitness() - recorded));
        }
        return check && !match ? Main.FAILURE : Main.OK;
    }
}
