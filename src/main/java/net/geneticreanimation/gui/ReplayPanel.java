package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;

/**
 * The world view with its replay controls: play/pause, restart, speed, and
 * whether to follow the newest generation. It draws what the {@link ViewerModel}'s player
 * shows and only calls the model. Confined to the Event Dispatch Thread.
 */
final class ReplayPanel extends JPanel {
    private final ViewerModel model;
    private final ReplayPlayer player;
    private final WorldView world = new WorldView();
    private final JButton playPause = new JButton("Pause");
    private final JButton restart = new JButton("Restart");
    private final JComboBox<ReplaySpeed> speed = new JComboBox<>(ReplaySpeed.values());
    private final JCheckBox followNewest = new JCheckBox("Follow newest", true);

    ReplayPanel(ViewerModel model) {
        super(new BorderLayout());
        this.model = model;
        this.player = model.player();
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
        model.addListener(new ViewerModel.Listener() {
            @Override
            public void changed(ViewerModel.Change change) {
                if (change == ViewerModel.Change.FOLLOW) {
                    followNewest.setSelected(model.followsNewest());
                }
            }
        });
        JPanel controls = new JPanel(new WrapLayout(FlowLayout.LEFT, 6, 2));
        controls.add(playPause);
        controls.add(restart);
        controls.add(new JLabel("Speed"));
        controls.add(speed);
        controls.add(followNewest);
        add(world, BorderLayout.CENTER);
        add(controls, BorderLayout.SOUTH);
        refresh();
    }

    WorldView world() {
        return world;
    }

    JButton playButton() {
        return playPause;
    }

    void changeSpeed(boolean faster) {
        ReplaySpeed current = player.speed();
        player.setSpeed(faster ? current.faster() : current.slower());
    }

    private void showFrame(ReplayFrame frame) {
        world.show(frame);
    }

    private void refresh() {
        ReplayTrack track = player.track();
        playPause.setEnabled(track != null);
        restart.setEnabled(track != null);
        playPause.setText(player.playing() ? "Pause" : "Play");
        if (speed.getSelectedItem() != player.speed()) {
            speed.setSelectedItem(player.speed());
        }
    }
}
