package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;

/**
 * The bottom line of the window: the running generation's progress and the model's status
 * line, which may take two lines rather than be cut off. Confined to the Event Dispatch Thread.
 */
final class StatusBar extends JPanel {
    private final ViewerModel model;
    private final JProgressBar progress = new JProgressBar();
    private final JLabel status = new JLabel();

    StatusBar(ViewerModel model) {
        super(new BorderLayout(8, 0));
        this.model = model;
        setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        progress.setStringPainted(true);
        progress.setPreferredSize(new Dimension(240, 18));
        progress.setToolTipText("Creatures evaluated in the running generation; the elite keeps its fitness"
                + " and is not evaluated again");
        status.setName("status");
        JPanel bar = new JPanel(new BorderLayout());
        bar.add(progress, BorderLayout.NORTH);
        add(bar, BorderLayout.WEST);
        add(status, BorderLayout.CENTER);
        model.addListener(new ViewerModel.Listener() {
            @Override
            public void changed(ViewerModel.Change change) {
                switch (change) {
                    case PROGRESS, RUN_STATE -> showProgress();
                    case STATUS -> showStatus();
                    default -> {
                    }
                }
            }
        });
        showProgress();
        showStatus();
    }

    private void showProgress() {
        int running = model.runningGeneration();
        if (!model.evolving() || running < 0) {
            progress.setMaximum(1);
            progress.setValue(0);
            progress.setString(switch (model.state()) {
                case WATCHED -> "watching";
                default -> model.generations().isEmpty() ? "idle" : model.generations().size() + " generations";
            });
            return;
        }
        int total = Math.max(1, model.evaluations());
        progress.setMaximum(total);
        progress.setValue(model.evaluated());
        progress.setString("generation " + running + ": " + model.evaluated() + " of " + model.evaluations()
                + " evaluated");
    }

    private void showStatus() {
        String text = model.status();
        status.setToolTipText(text);
        // HTML lets a long line wrap within the window's width instead of being cut.
        status.setText("<html>" + text.replace("&", "&amp;").replace("<", "&lt;") + "</html>");
    }

    /** The status line's plain text. */
    String text() {
        return model.status();
    }
}
