package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;

/**
 * The bottom line of the window: the running generation's progress and a line of status.
 * Confined to the Event Dispatch Thread.
 */
final class StatusBar extends JPanel {
    private final JProgressBar progress = new JProgressBar();
    private final JLabel status = new JLabel("Ready. Press F5 to start evolving.");
    private int generation = -1;

    StatusBar() {
        super(new BorderLayout(8, 0));
        setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        progress.setStringPainted(true);
        progress.setString("idle");
        progress.setPreferredSize(new Dimension(260, 18));
        add(progress, BorderLayout.WEST);
        add(status, BorderLayout.CENTER);
    }

    void generationStarted(int number, int evaluations) {
        generation = number;
        progress.setMaximum(Math.max(1, evaluations));
        show(0);
    }

    void evaluated(int done) {
        if (generation >= 0) {
            show(done);
        }
    }

    void generationDone() {
        show(progress.getMaximum());
    }

    private void show(int done) {
        progress.setValue(done);
        progress.setString("generation " + generation + ": " + done + " / " + progress.getMaximum());
    }

    /** The run is over; {@code how} says how, e.g. "done". */
    void runEnded(String how) {
        generation = -1;
        progress.setValue(0);
        progress.setString(how);
    }

    void setText(String text) {
        status.setText(text);
    }
}
