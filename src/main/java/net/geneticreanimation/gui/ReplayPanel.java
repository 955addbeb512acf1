package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.util.List;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JSlider;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * The world view, the views placed beside it ({@link View.Place#BESIDE_WORLD}), and the replay controls: play/pause,
 * restart, speed, whether to follow the newest generation, and a seek bar over the replay's
 * steps with the step and time shown. It draws what the {@link ViewerModel}'s player shows and
 * only calls the model. Confined to the Event Dispatch Thread.
 */
final class ReplayPanel extends JPanel {
    private final ViewerModel model;
    private final ReplayPlayer player;
    private final WorldView world;
    /** The views placed beside the world, as their registry entries say. */
    private final PlacedViews beside;
    private final JButton playPause = new JButton("Pause");
    private final JButton restart = new JButton("Restart");
    private final JComboBox<ReplaySpeed> speed = new JComboBox<>(ReplaySpeed.values());
    private final JCheckBox followNewest = new JCheckBox("Follow newest", true);
    /** The replay's steps, 0 to its life span; dragging it seeks. */
    private final JSlider seek = new JSlider(0, 1, 0);
    /** Its own validate root, of a fixed size: a new text redraws the label alone, not the window's layout. */
    private final JLabel readout = new JLabel(readoutText(0, 0, 0)) {
        @Override
        public boolean isValidateRoot() {
            return true;
        }
    };
    /**
     * While a replay plays, the seek bar and readout follow it every few frames only (4 to 10
     * times a second): each update is drawing time, which a run evolving here shares.
     */
    static final int FRAMES_PER_SEEK_UPDATE = 6;
    private int framesSinceUpdate;
    private boolean quiet;

    ReplayPanel(ViewerModel model) {
        super(new BorderLayout());
        this.model = model;
        this.player = model.player();
        this.world = new WorldView(player::companionFrames);
        world.setDebug(() -> model.shows(View.DEBUG), player::track);
        // A click on another animal of the whole generation replays that one.
        world.onPick(k -> {
            int individual = model.companionIndividual(player.companionShown(k));
            if (individual >= 0 && model.replayedGeneration() >= 0) {
                model.chooseIndividual(model.replayedGeneration(), individual);
            }
        });
        this.beside = new PlacedViews(View.Place.BESIDE_WORLD, model, world);
        player.addView(this::showFrame);
        player.addStateListener(this::refresh);
        speed.setSelectedItem(ReplaySpeed.NORMAL);
        speed.setFocusable(false);
        speed.setToolTipText("Physics steps shown per frame; 1x is the original's 8 steps per frame at 60 frames/s");
        speed.addActionListener(e -> {
            if (speed.getSelectedItem() != player.speed()) {
                player.setSpeed((ReplaySpeed) speed.getSelectedItem());
            }
        });
        playPause.setName("play");
        playPause.addActionListener(e -> player.togglePlaying());
        restart.addActionListener(e -> player.restart());
        followNewest.setToolTipText("When a replay ends, replay the best of the newest finished generation"
                + " (never while the pointer is over the list or the chart)");
        followNewest.addActionListener(e -> model.setFollowNewest(followNewest.isSelected()));
        readout.setName("readout");
        java.awt.Dimension widest = new JLabel(readoutText(ReplayTrack.MAX_STEPS, ReplayTrack.MAX_STEPS, 0.07)).getPreferredSize();
        readout.setPreferredSize(widest);
        readout.setMinimumSize(widest);
        seek.setName("seek");
        seek.setFocusable(false);
        seek.setToolTipText("The replay's steps: drag to any step simulated so far (Left / Right: one step back"
                + " or on, Shift: one second)");
        seek.addChangeListener(e -> {
            if (!quiet) {
                player.seek(seek.getValue());
            }
        });
        model.addListener(new ModelListener() {
            @Override
            public void followChanged() {
                followNewest.setSelected(model.followsNewest());
            }

            @Override
            public void runStateChanged() {
                world.setHint(hintFor(model.state()));
            }
        });
        JPanel controls = new JPanel(new WrapLayout(FlowLayout.LEFT, 6, 2));
        controls.add(playPause);
        controls.add(restart);
        controls.add(new JLabel("Speed"));
        controls.add(speed);
        controls.add(followNewest);
        controls.add(readout);
        JPanel south = new JPanel(new BorderLayout());
        south.add(seek, BorderLayout.NORTH);
        south.add(controls, BorderLayout.CENTER);
        add(world, BorderLayout.CENTER);
        add(beside, BorderLayout.EAST);
        add(south, BorderLayout.SOUTH);
        refresh();
    }

    WorldView world() {
        return world;
    }

    BrainView brain() {
        return (BrainView) beside.get(View.BRAIN);
    }

    JButton playButton() {
        return playPause;
    }

    void changeSpeed(boolean faster) {
        ReplaySpeed current = player.speed();
        player.setSpeed(faster ? current.faster() : current.slower());
    }

    /** The world view's lines while nothing is replayed, for the run's {@code state}. */
    static List<String> hintFor(RunState state) {
        return switch (state) {
            case EVOLVING, PAUSED -> WorldView.EVOLVING_HINT;
            case WATCHED -> WorldView.WATCHING_HINT;
            case AT_REST -> WorldView.START_HINT;
        };
    }

    JSlider seekBar() {
        return seek;
    }

    /** Steps one physics step ({@code seconds} false) or one second of them back ({@code delta} −1) or on (+1). */
    void step(int delta, boolean seconds) {
        Replayable replayed = model.replayed();
        int steps = seconds && replayed != null
                ? (int) Math.max(1, Math.round(1 / replayed.config().physics().timeStep())) : 1;
        player.stepBy(delta * steps);
    }

    private void showFrame(ReplayFrame frame) {
        world.show(frame);
        framesSinceUpdate++;
        if (frame == null || !player.playing() || framesSinceUpdate >= FRAMES_PER_SEEK_UPDATE) {
            showStep();
        }
    }

    /** The seek bar and the readout at the step shown. */
    private void showStep() {
        framesSinceUpdate = 0;
        ReplayTrack track = player.track();
        int lifespan = track == null ? 0 : track.lifespan();
        int step = track == null ? 0 : player.step();
        quiet = true;
        try {
            if (seek.getMaximum() != Math.max(1, lifespan)) {
                seek.setMaximum(Math.max(1, lifespan));
            }
            if (!seek.getValueIsAdjusting() && seek.getValue() != step) {
                seek.setValue(step);
            }
        } finally {
            quiet = false;
        }
        seek.setEnabled(track != null);
        Replayable replayed = model.replayed();
        double timeStep = replayed == null ? 0 : replayed.config().physics().timeStep();
        String text = readoutText(step, lifespan, timeStep);
        if (!text.equals(readout.getText())) {
            readout.setText(text);
        }
    }

    /** E.g. "step 1200 / 4000, 20.00 s"; the time is the simulated time at that step. */
    static String readoutText(int step, int lifespan, double timeStep) {
        return String.format(java.util.Locale.ROOT, "step %d / %d, %.2f s", step, lifespan, step * timeStep);
    }

    private void refresh() {
        ReplayTrack track = player.track();
        playPause.setEnabled(track != null);
        restart.setEnabled(track != null);
        playPause.setText(player.playing() ? "Pause" : "Play");
        if (speed.getSelectedItem() != player.speed()) {
            speed.setSelectedItem(player.speed());
        }
        showStep();
    }
}
