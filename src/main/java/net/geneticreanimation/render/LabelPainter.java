package net.geneticreanimation.render;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import java.util.List;
import java.util.Locale;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.sim.ReplayFrame;

/**
 * Draws a world's words and scales: the fitness labels over the animals, the distance scale
 * along the ground, the metre bar, and the fitness, step and record in the top right corner.
 * Stateless and thread-safe.
 */
final class LabelPainter {
    /** Distance scale: a tick every 50 px, a label every 100 px. */
    private static final int TICK_PX = 50;
    private static final int LABEL_PX = 100;
    /** A label's foot lies at least this far above a part's centre, px: a worm segment's height. */
    private static final double LABEL_ABOVE_CENTRE_PX = BodyDefinition.SEGMENT_HEIGHT_PX;
    /**
     * Or, above a part reaching higher, this far below its top edge, px (the label's descent
     * keeps its digits clear of it): a worm's segment, at most 11.2 px, never does, so a worm's
     * labels stay where they always were.
     */
    private static final double LABEL_INTO_TOP_PX = 2;

    private LabelPainter() {
    }

    /** An animal's fitness so far, as its label says it. */
    static String label(ReplayFrame frame) {
        return frame.failed() ? "broke" : Long.toString(Math.round(frame.fitness()));
    }

    /**
     * {@code text} above the animal's highest part ({@link #LABEL_ABOVE_CENTRE_PX} above its
     * centre, or for a part that reaches higher, at its top), unless it would overlap a label
     * {@code placed} already.
     */
    static void label(Graphics2D g, WorldPainter.Camera camera, double zoom, ReplayFrame frame, BodyDrawing drawing,
                              String text, Color colour, List<Rectangle2D> placed) {
        Pose pose = frame.pose();
        double centre = 0;
        double top = Double.POSITIVE_INFINITY;
        for (int i = 0; i < pose.parts(); i++) {
            centre += pose.x(i) / pose.parts();
            top = Math.min(top, pose.y(i) - Math.max(LABEL_ABOVE_CENTRE_PX, drawing.aboveCentre(pose, i) - LABEL_INTO_TOP_PX));
        }
        FontMetrics metrics = g.getFontMetrics();
        float x = (float) (camera.x(centre, zoom) - metrics.stringWidth(text) / 2.0);
        float y = (float) (camera.y(top, zoom) - metrics.getDescent());
        // A space's width clear on each side, so that two labels never read as one number.
        double pad = Math.max(3, metrics.stringWidth(" "));
        Rectangle2D box = new Rectangle2D.Double(x - pad, y - metrics.getAscent(), metrics.stringWidth(text) + 2 * pad,
                metrics.getHeight());
        for (Rectangle2D other : placed) {
            if (other.intersects(box)) {
                return;
            }
        }
        placed.add(box);
        g.setColor(colour);
        g.drawString(text, x, y);
    }

    static void paintScale(Graphics2D g, WorldPainter.Camera camera, double zoom, int width, int height,
                                   ReplayFrame frame) {
        Font font = labelFont(height);
        g.setFont(font);
        FontMetrics metrics = g.getFontMetrics();
        g.setStroke(new BasicStroke(1f));
        Terrain terrain = frame.effectors().habitat().terrain();
        double start = frame.startXPx();
        long first = (long) Math.floor((camera.leftPx() - start) / TICK_PX);
        long last = (long) Math.ceil((camera.leftPx() + width / zoom - start) / TICK_PX);
        for (long k = first; k <= last; k++) {
            long distance = k * TICK_PX;
            double x = camera.x(start + distance, zoom);
            double groundY = camera.y(terrain.groundYPx(start + distance), zoom);
            boolean labelled = distance % LABEL_PX == 0;
            double tick = (labelled ? 8 : 4) * zoom;
            g.setColor(distance == 0 ? WorldPainter.WORM_OUTLINE : WorldPainter.SCALE);
            g.draw(new Line2D.Double(x, groundY, x, groundY + tick));
            String label = Long.toString(distance);
            double labelLeft = x - metrics.stringWidth(label) / 2.0;
            // A label the view's edge would cut is left out: "100" cut to "00" misleads.
            if (labelled && labelLeft >= 0 && labelLeft + metrics.stringWidth(label) <= width) {
                g.drawString(label, (float) labelLeft, (float) (groundY + tick + metrics.getAscent() + 1));
            }
        }
        double metrePx = 1.0 / frame.metresPerPixel();
        float barY = height - metrics.getDescent() - 4;
        float barX = 8;
        g.setColor(WorldPainter.SCALE);
        g.draw(new Line2D.Double(barX, barY, barX + metrePx * zoom, barY));
        g.draw(new Line2D.Double(barX, barY - 3, barX, barY + 3));
        g.draw(new Line2D.Double(barX + metrePx * zoom, barY - 3, barX + metrePx * zoom, barY + 3));
        g.drawString("1 m", (float) (barX + metrePx * zoom + 5), barY + metrics.getAscent() / 2f - 1);
    }

    static void paintText(Graphics2D g, int width, int height, ReplayFrame frame) {
        Font big = labelFont(height).deriveFont(Font.BOLD, Math.max(11f, height / 14f));
        Font small = labelFont(height);
        String fitness = frame.failed() ? "simulation broke" : "fitness " + format(frame.fitness());
        String steps = "step " + frame.step() + " / " + frame.lifespan();
        String record = recordLine(frame);
        int margin = Math.max(6, height / 40);
        g.setColor(WorldPainter.TEXT);
        g.setFont(big);
        FontMetrics bigMetrics = g.getFontMetrics();
        float y = margin + bigMetrics.getAscent();
        g.drawString(fitness, width - margin - bigMetrics.stringWidth(fitness), y);
        g.setFont(small);
        FontMetrics smallMetrics = g.getFontMetrics();
        y += smallMetrics.getHeight();
        g.drawString(steps, width - margin - smallMetrics.stringWidth(steps), y);
        if (record != null) {
            y += smallMetrics.getHeight();
            g.drawString(record, width - margin - smallMetrics.stringWidth(record), y);
        }
        if (frame.caption() != null && !frame.caption().isEmpty()) {
            g.drawString(frame.caption(), margin, margin + smallMetrics.getAscent());
        }
    }

    /** At the end of a replay: the recorded fitness and whether the replay reproduced it. */
    static String recordLine(ReplayFrame frame) {
        if (!frame.finished() || Double.isNaN(frame.recordedFitness())) {
            return Double.isNaN(frame.recordedFitness()) ? null : "recorded " + formatRecorded(frame.recordedFitness());
        }
        return "recorded " + formatRecorded(frame.recordedFitness())
                + (frame.matchesRecord() ? ": exact match" : ": differs");
    }

    static String formatRecorded(double fitness) {
        return fitness == Score.FAILED_FITNESS ? "failed" : format(fitness);
    }

    static String format(double fitness) {
        return String.format(Locale.ROOT, "%.2f", fitness);
    }

    static Font labelFont(int height) {
        int size = Math.round(Math.max(9f, height / 22f));
        Font[] fonts = LABEL_FONTS;
        if (size < fonts.length) {
            return fonts[size];
        }
        return new Font(Font.SANS_SERIF, Font.PLAIN, size);
    }

    /** The label fonts of the usual sizes, made once: fonts are immutable, and a frame asks for several. */
    static final Font[] LABEL_FONTS = new Font[64];

    static {
        for (int size = 0; size < LABEL_FONTS.length; size++) {
            LABEL_FONTS[size] = new Font(Font.SANS_SERIF, Font.PLAIN, size);
        }
    }
}
