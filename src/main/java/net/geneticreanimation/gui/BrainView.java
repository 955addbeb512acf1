package net.geneticreanimation.gui;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import javax.swing.JComponent;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.render.BrainPainter;
import net.geneticreanimation.render.BrainReading;
import net.geneticreanimation.render.ReplayFrame;

/**
 * The replayed worm's brain beside the world, stepping with the replay: drawn by
 * {@link BrainPainter} from the frame shown and the replayed genome's weights. Confined to the
 * Event Dispatch Thread.
 */
final class BrainView extends JComponent {
    private final BrainPainter painter = new BrainPainter();
    private final ViewerModel model;
    private ReplayFrame frame;

    BrainView(ViewerModel model) {
        this.model = model;
        setName("brain");
        setPreferredSize(new Dimension(240, 240));
        setMinimumSize(new Dimension(160, 160));
        setOpaque(true);
        model.player().addView(next -> {
            frame = next;
            if (isShowing()) {
                repaint();
            }
        });
    }

    ReplayFrame frame() {
        return frame;
    }

    @Override
    protected void paintComponent(Graphics g) {
        Replayable replayed = model.replayed();
        Genome genome = replayed == null ? null : replayed.genome();
        BrainReading reading = frame == null ? BrainReading.NONE : frame.brain();
        int outputs = frame == null ? 0 : frame.pose().segments() - 1;
        painter.paint((Graphics2D) g, getWidth(), getHeight(), genome, reading, outputs);
    }
}
