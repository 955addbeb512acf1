package net.geneticreanimation.gui;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import javax.swing.JFrame;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * What the window does when scripted ({@code gui --screenshot FILE} and/or
 * {@code --exit-when-done}): once the run is over (or the run opened), replay the last
 * generation's best to its end at the fastest speed, save the screenshot, and close. A problem
 * ends the script, since no picture will come: it is kept for the command to report, and the
 * window closes. Unscripted, it does nothing.
 *
 * <p>Confined to the Event Dispatch Thread.
 */
final class Script {
    private final ViewerRequest request;
    private final JFrame window;
    private final ViewerModel model;
    private final ChartView chart;
    /** Replaying the last generation's best to its end before the screenshot. */
    private boolean finishing;
    private String problem;

    Script(ViewerRequest request, JFrame window, ViewerModel model, ChartView chart) {
        this.request = request;
        this.window = window;
        this.model = model;
        this.chart = chart;
        model.player().addStateListener(this::replayStateChanged);
    }

    /** Whether the window runs a script: then it starts at once and asks the user nothing. */
    boolean active() {
        return request.startsAtOnce();
    }

    /** The problem that ended the script, or null. */
    String problem() {
        return problem;
    }

    /** A problem ends the script: it is kept and the window closes. */
    void fail(String message) {
        problem = message;
        window.dispose();
    }

    /** The run is over, {@code last} its last finished generation (null if none), {@code runProblem} why it failed (null if not). */
    void runEnded(Generation last, String runProblem) {
        if (runProblem != null) {
            problem = runProblem;
        }
        if (active()) {
            finish(last);
        }
    }

    /** A run was opened: show its newest generation's best to its end, as at the end of a run. */
    void opened(RunHistory history) {
        if (active()) {
            finish(history.generations().isEmpty() ? null
                    : history.generations().get(history.generations().size() - 1));
        }
    }

    private void finish(Generation last) {
        if (last == null || problem != null || !ReplayTrack.holds(model.runConfig().lifespan())) {
            if (problem == null) {
                request.screenshot().ifPresent(this::saveScreenshot);
            }
            if (problem != null) {
                window.dispose();
            } else {
                closeIfAsked();
            }
            return;
        }
        finishing = true;
        model.player().setSpeed(ReplaySpeed.FASTEST);
        model.replayGeneration(last.number());
    }

    private void replayStateChanged() {
        ReplayPlayer player = model.player();
        if (finishing && player.atEnd()) {
            finishing = false;
            player.setSpeed(ReplaySpeed.NORMAL);
            player.showEnd();
            request.screenshot().ifPresent(this::saveScreenshot);
            closeIfAsked();
        }
    }

    private void closeIfAsked() {
        if (request.exitWhenDone()) {
            window.dispose();
        }
    }

    private void saveScreenshot(Path file) {
        chart.chart().hold(false);
        window.validate();
        BufferedImage image = new BufferedImage(window.getRootPane().getWidth(), window.getRootPane().getHeight(),
                BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        window.getRootPane().paint(g);
        g.dispose();
        try {
            ByteArrayOutputStream png = new ByteArrayOutputStream();
            ImageIO.write(image, "png", png);
            OutputFiles.write("--screenshot", file, List.of(), png.toByteArray());
            model.setMessage("Screenshot saved to " + file);
        } catch (IOException e) {
            problem = "cannot write the screenshot " + file + ": " + e.getMessage();
        }
    }
}
