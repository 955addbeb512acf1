package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import javax.swing.BorderFactory;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JTextArea;
import javax.swing.Timer;
import javax.swing.UIManager;

/**
 * The bottom of the window: the running generation's progress and the model's status line,
 * which wraps into a second line rather than be cut off. Confined to the Event Dispatch Thread.
 */
final class StatusBar extends JPanel {
    /**
     * During a run, progress and status change a dozen times a second or more (every evaluation,
     * every generation); the bar shows them at most this often, since repainting it at every
     * change took measurably from evolution (docs/history/performance.md).
     */
    static final int REFRESH_MS = 200;
    private final ViewerModel model;
    private final Timer refresh = new Timer(REFRESH_MS, e -> showAll());
    private final JProgressBar progress = new JProgressBar();
    /** Two lines that wrap at words, so a long status is never cut off. */
    private final JTextArea status = new JTextArea(2, 20);

    StatusBar(ViewerModel model) {
        super(new BorderLayout(8, 0));
        this.model = model;
        setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        progress.setStringPainted(true);
        // As wide as the longest progress text, so it is never cut ("eneration 13: ... kep").
        int widest = progress.getFontMetrics(progress.getFont()).stringWidth(progressText(99_999, 99_999, 99_999,
                100_099));
        progress.setPreferredSize(new Dimension(Math.max(300, widest + 24), Math.max(18,
                progress.getFontMetrics(progress.getFont()).getHeight() + 4)));
        progress.setToolTipText("Creatures evaluated in the running generation; the elite keeps its fitness"
                + " and is not evaluated again");
        status.setName("status");
        status.setLineWrap(true);
        status.setWrapStyleWord(true);
        status.setEditable(false);
        status.setFocusable(false);
        status.setOpaque(false);
        status.setBorder(null);
        status.setFont(UIManager.getFont("Label.font"));
        JPanel bar = new JPanel(new BorderLayout());
        bar.add(progress, BorderLayout.NORTH);
        add(bar, BorderLayout.WEST);
        add(status, BorderLayout.CENTER);
        // A run starting or ending shows at once; the changes in between, gathered.
        model.addListener(new ModelListener() {
            @Override
            public void runStateChanged() {
                showAll();
            }

            @Override
            public void progressed() {
                gather();
            }

            @Override
            public void statusChanged() {
                gather();
            }
        });
        refresh.setRepeats(false);
        showAll();
    }

    private void gather() {
        if (!refresh.isRunning()) {
            refresh.start();
        }
    }

    private void showAll() {
        refresh.stop();
        showProgress();
        showStatus();
    }

    /**
     * The bar keeps its height whatever its text, so a change of text lays out the bar alone,
     * not the whole window, several times a second during a run.
     */
    @Override
    public boolean isValidateRoot() {
        return true;
    }

    private void showProgress() {
        RunProgress counts = model.counts();
        int running = counts.running();
        if (!model.evolving() || running < 0) {
            progress.setMaximum(1);
            progress.setValue(0);
            progress.setString(switch (model.state()) {
                case WATCHED -> "watching";
                default -> model.generations().isEmpty() ? "idle" : model.generations().size() + " generations";
            });
            return;
        }
        progress.setMaximum(Math.max(1, counts.evaluations()));
        progress.setValue(counts.evaluated());
        progress.setString(progressText(running, counts.evaluated(), counts.evaluations(),
                model.runConfig().ga().populationSize()));
    }

    /**
     * E.g. "generation 3: 8 of 9 evaluated, 1 elite kept": the elite keeps its fitness and is not
     * evaluated again, which is why a population of 10 shows 9 to evaluate.
     */
    static String progressText(int running, int evaluated, int evaluations, int population) {
        int kept = population - evaluations;
        return "generation " + running + ": " + evaluated + " of " + evaluations + " evaluated"
                + (kept > 0 ? ", " + kept + " elite kept" : "");
    }

    private void showStatus() {
        String text = model.status();
        if (!text.equals(status.getText())) {
            status.setToolTipText(text);
            status.setText(text);
        }
    }

    /** The status line's plain text. */
    String text() {
        return model.status();
    }
}
