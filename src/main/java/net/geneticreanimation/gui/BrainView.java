package net.geneticreanimation.gui;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import javax.swing.JComponent;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.render.BrainPainter;
import net.geneticreanimation.render.NodeRoles;
import net.geneticreanimation.sim.BrainReading;
import net.geneticreanimation.sim.ReplayFrame;

/**
 * The replayed animal's brain beside the world, stepping with the replay: drawn by
 * {@link BrainPainter} from the frame shown and the replayed genome's weights, with its legend;
 * pointing at a node names its role ({@link NodeRoles}) and value. Confined to the Event
 * Dispatch Thread.
 */
final class BrainView extends JComponent {
    private final BrainPainter painter = new BrainPainter();
    private final ViewerModel model;
    private ReplayFrame frame;
    private final SoftwareBuffer buffer = new SoftwareBuffer();
    private BufferedImage weights;
    private Genome weightsGenome;
    /** The genome whose weights {@link #brainWeights} holds. */
    private Genome weightsOfGenome;
    private Genome brainWeights;
    private NodeRoles roles;
    private final java.util.function.IntConsumer onJoint;
    private net.geneticreanimation.creature.Blueprint rolesOf;

    /** @param onJoint told the joint that the node under the pointer drives (0-based), or -1 */
    BrainView(ViewerModel model, java.util.function.IntConsumer onJoint) {
        this.model = model;
        this.onJoint = onJoint;
        setName("brain");
        setMinimumSize(new Dimension(160, 160));
        // A square as tall as the room it is given: its width follows its height.
        addComponentListener(new java.awt.event.ComponentAdapter() {
            @Override
            public void componentResized(java.awt.event.ComponentEvent e) {
                if (Math.abs(getWidth() - getPreferredSize().width) > 1) {
                    revalidate();
                }
            }
        });
        setOpaque(true);
        // Registers the view with the tooltip manager; the text comes from getToolTipText(MouseEvent).
        setToolTipText("");
        addMouseMotionListener(new java.awt.event.MouseMotionAdapter() {
            @Override
            public void mouseMoved(java.awt.event.MouseEvent e) {
                pointAt(e.getX(), e.getY());
            }
        });
        addMouseListener(new java.awt.event.MouseAdapter() {
            @Override
            public void mouseExited(java.awt.event.MouseEvent e) {
                onJoint.accept(-1);
            }
        });
        model.player().addView(next -> {
            frame = next;
            if (isShowing()) {
                repaint();
            }
        });
    }

    /**
     * A square as tall as the view is (at least 240 px before it is laid out), never wider than
     * half of the room its place is in (the panel that holds the world and its {@link
     * PlacedViews}), so the world keeps the larger share.
     */
    @Override
    public Dimension getPreferredSize() {
        int side = getHeight() > 0 ? getHeight() : 240;
        java.awt.Container room = getParent() instanceof PlacedViews placed ? placed.getParent() : getParent();
        int half = room == null || room.getWidth() == 0 ? side : room.getWidth() / 2;
        return new Dimension(Math.max(160, Math.min(side, half)), side);
    }

    ReplayFrame frame() {
        return frame;
    }

    /** The pointer is at ({@code x}, {@code y}): the joint its node drives is ringed in the world. */
    void pointAt(int x, int y) {
        Replayable replayed = model.replayed();
        int node = replayed == null ? -1 : BrainPainter.nodeAt(x, y, replayed.config().blueprint().brain().nodes(),
                getWidth(), getHeight());
        onJoint.accept(node >= 0 ? roles(replayed).jointOf(node) : -1);
    }

    /** The role and value of the node under the pointer, or null. */
    @Override
    public String getToolTipText(java.awt.event.MouseEvent event) {
        return describe(event.getX(), event.getY());
    }

    /**
     * What the node at ({@code x}, {@code y}) is for, and its value now, or in a matrix the weight
     * of the cell there (j->i); null where there is none.
     */
    String describe(int x, int y) {
        Replayable replayed = model.replayed();
        if (replayed == null) {
            return null;
        }
        int nodes = replayed.config().blueprint().brain().nodes();
        java.util.Optional<int[]> weight = BrainPainter.weightAt(x, y, nodes, getWidth(), getHeight());
        if (weight.isPresent()) {
            int to = weight.get()[0];
            int from = weight.get()[1];
            return String.format(java.util.Locale.ROOT, "weight from node %d to node %d: %+.3f", from, to,
                    brainWeights(replayed).gene(to * nodes + from));
        }
        int node = BrainPainter.nodeAt(x, y, nodes, getWidth(), getHeight());
        if (node < 0) {
            return null;
        }
        BrainReading reading = frame == null ? BrainReading.NONE : frame.brain();
        String value = reading.size() == nodes ? String.format(java.util.Locale.ROOT, "; value %+.3f", reading.node(node))
                : "";
        return roles(replayed).describe(node) + value;
    }

    /** The brain's weights of {@code replayed}'s genome (without any body genes), worked out once per genome. */
    private Genome brainWeights(Replayable replayed) {
        if (replayed == null) {
            return null;
        }
        if (replayed.genome() != weightsOfGenome) {
            weightsOfGenome = replayed.genome();
            brainWeights = replayed.brainWeights();
        }
        return brainWeights;
    }

    /** The roles of {@code replayed}'s brain, worked out once per body and brain. */
    private NodeRoles roles(Replayable replayed) {
        if (roles == null || !replayed.config().blueprint().equals(rolesOf)) {
            rolesOf = replayed.config().blueprint();
            roles = NodeRoles.of(rolesOf);
        }
        return roles;
    }

    @Override
    protected void paintComponent(Graphics g) {
        buffer.paint(this, g, this::paintBrain);
    }

    private void paintBrain(Graphics2D g) {
        Replayable replayed = model.replayed();
        Genome genome = brainWeights(replayed);
        BrainReading reading = frame == null ? BrainReading.NONE : frame.brain();
        NodeRoles roles = replayed == null ? null : roles(replayed);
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
        painter.paintState(g, getWidth(), getHeight(), genome, reading, roles);
    }
}
