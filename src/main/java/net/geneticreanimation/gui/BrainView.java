package net.geneticreanimation.gui;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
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
    private final SoftwareBuffer buffer = new SoftwareBuffer();
    private BufferedImage weights;
    private Genome weightsGenome;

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
        buffer.paint(this, g, this::paintBrain);
    }

    private void paintBrain(Graphics2D g) {
        Replayable replayed = model.replayed();
        Genome genome = replayed == null ? null : replayed.genome();
        BrainReading reading = frame == null ? BrainReading.NONE : frame.brain();
        int outputs = frame == null ? 0 : frame.pose().segments() - 1;
        // The weights never change during a replay: drawn once per genome and size, then copied.
        if (weights == null || weightsGenome != genome || weights.getWidth() != getWidth()
                || weights.getHeight() != getHeight()) {
            weights = new BufferedImage(Math.max(1, getWidth()), Math.max(1, getHeight()), BufferedImage.TYPE_INT_RGB);
            Graphics2D w = weights.createGraphics();
            painter.paintWeights(w, getWidth(), getHeight(), genome);
            w.dispose();
            weightsGenome = genome;
        }
        g.drawImage(weights, 0, 0, null);
        painter.paintState(g, getWidth(), getHeight(), genome, reading, outputs);
    }
}
