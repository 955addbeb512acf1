package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;

/**
 * The world view with its replay controls: play/pause, restart, speed, the step counter, and
 * whether to follow the newest generation. Confined to the Event Dispatch Thread.
 */
final class ReplayPanel extends JPanel {
    private final WorldView world = new WorldView();
    private final JButton playPause = new JButton("Pause");
    private final JButton restart = new JButton("Restart");
    private final JComboBox<ReplaySpeed> speed = new JComboBox<>(ReplaySpeed.values());
    private final StepCounter steps = new StepCounter();
    private final JCheckBox followLatest = new JCheckBox("Follow the newest generation", true);
    private final ReplayPlayer player;

    /** @param onEnd told once each time a replay has shown its last step */
    ReplayPanel(Runnable onEnd) {
        super(new BorderLayout());
        player = new ReplayPlayer(this::showFrame, this::refresh, onEnd);
        speed.setSelectedItem(ReplaySpeed.NORMAL);
        speed.setFocusable(false);
        speed.setToolTipText("Physics steps shown per frame; 1x is the original's 8 steps per frame at 60 frames/s");
        speed.addActionListener(e -> player.setSpeed((ReplaySpeed) speed.getSelectedItem()));
        playPause.addActionListener(e -> player.togglePlaying());
        restart.addActionListener(e -> player.restart());
        followLatest.setToolTipText("When a replay ends, replay the best of the newest finished generation");
        JPanel controls = new JPanel(new FlowLayout(FlowLayout.LEFT, 6, 2));
        controls.add(playPause);
        controls.add(restart);
        controls.add(new JLabel("Speed"));
        controls.add(speed);
        controls.add(steps);
        controls.add(followLatest);
        add(world, BorderLayout.CENTER);
        add(controls, BorderLayout.SOUTH);
        refresh();
    }

    ReplayPlayer player() {
        return player;
    }

    WorldView world() {
        return world;
    }

    boolean followsLatest() {
        return followLatest.isSelected();
    }

    void setFollowsLatest(boolean follow) {
        followLatest.setSelected(follow);
    }

    void changeSpeed(boolean faster) {
        ReplaySpeed current = player.speed();
        speed.setSelectedItem(faster ? current.faster() : current.slower());
    }

    private void showFrame(ReplayFrame frame) {
        world.show(frame);
        steps.show(frame.step(), frame.lifespan());
    }

    private void refresh() {
        ReplayTrack track = player.track();
        playPause.setEnabled(track != null);
        restart.setEnabled(track != null);
        playPause.setText(player.playing() ? "Pause" : "Play");
        if (track == null) {
            steps.showNone();
        }
        if (speed.getSelectedItem() != player.speed()) {
            speed.setSelectedItem(player.speed());
        }
    }
}
