package net.geneticreanimation.gui;

import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.ResumePoint;

/**
 * A saved run for the window to continue: where it continues, and the generations already in
 * its folder, which the window shows before the run goes on. Read completely and checked
 * before the window changes anything, so a bad folder changes nothing. Reading a long run
 * takes a while (about 2 s for 1000 generations of 100 worms), so the window reads off the
 * Event Dispatch Thread. Its values are immutable; like its {@link ResumePoint}, it serves
 * one resume, handed from the thread that read it to the one that resumes it.
 *
 * @param point        where the run continues
 * @param generations  every complete generation in the folder, oldest first; none for a
 *                     finished run, which has nothing to resume and is not read further
 */
public record ResumedRun(ResumePoint point, List<Generation> generations) {
    public ResumedRun {
        Objects.requireNonNull(point, "point");
        generations = List.copyOf(generations);
    }

    /**
     * Reads the run in {@code directory} without changing it, and simulates its last complete
     * generation again to check it (see {@link ResumePoint#checkBySimulation}).
     *
     * @throws InputFileException      if it is not a run folder, or a file in it is malformed or
     *                                 contradicts another
     * @throws InvalidSettingException if its {@code run.properties} holds a value out of range
     */
    public static ResumedRun read(Path directory)
            throws InputFileException, InvalidSettingException, InterruptedException {
        ResumePoint point = ResumePoint.read(directory);
        if (point.finished()) {
            return new ResumedRun(point, List.of());
        }
        point.checkBySimulation(Runtime.getRuntime().availableProcessors());
        return new ResumedRun(point, point.completeGenerations());
    }

    /** Whether every configured generation is already complete: nothing to resume. */
    public boolean finished() {
        return point.finished();
    }

    /** The line that says a finished run has nothing to resume. */
    public String finishedText() {
        return "the run in " + point.folder().directory() + " is already complete ("
                + point.config().generations() + " generations); there is nothing to resume";
    }
}
