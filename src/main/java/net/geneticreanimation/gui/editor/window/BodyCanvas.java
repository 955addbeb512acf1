package net.geneticreanimation.gui.editor.window;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Cursor;
import java.awt.Dimension;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Rectangle;
import java.awt.RenderingHints;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.Consumer;
import javax.swing.JComponent;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.BodyDefinition.Joint;
import net.geneticreanimation.creature.BodyDefinition.Part;
import net.geneticreanimation.creature.BodyDefinition.Problem;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.gui.editor.BodyDraft;
import net.geneticreanimation.gui.editor.BodyEditor;
import net.geneticreanimation.gui.editor.Selection;

/**
 * The body drawn in the arena's pixels (y down, the ground's top at y = 190, the wall's face at
 * x = −390) over a grid, zoomed and panned, and edited with the pointer ({@link CanvasPointer}):
 * drag on empty ground to add a part (in the part tool) or to select the parts inside the box;
 * drag a part (or the
 * selection) to move it; drag a selected part's corner handles to resize it and its round
 * handle to turn it; drag a joint's point; the part or joint at fault is outlined in red. The
 * wheel zooms about the pointer; the middle or right button pans. Confined to the Event
 * Dispatch Thread.
 */
final class BodyCanvas extends JComponent {
    /** What a press and drag does. */
    enum Tool { SELECT, PART, JOINT }

    private static final Color GROUND = new Color(0xC8B89A);
    private static final Color WALL = new Color(0x9A9A9A);
    private static final Color GRID = new Color(0xE6E9EE);
    static final Color PART = new Color(0xA9C8E8);
    static final Color TRACKED = new Color(0x5C93C8);
    static final Color SELECTED = new Color(0x1F5FBF);
    /** The outline of the part or joint at fault. */
    static final Color FAULT = new Color(0xD62020);
    static final int HANDLE = 4;
    private static final int ROTATE_REACH = 14;

    private final BodyEditor editor;
    private Tool tool = Tool.SELECT;
    private boolean snapping = true;
    private int gridStep = 10;
    /** Screen pixels per arena pixel, and the arena point at the component's top left. */
    private double scale = 3;
    private double originX = -400;
    private double originY = 60;
    private Consumer<String> hint = text -> { };
    private Pose ghost;
    private final CanvasPointer pointer;

    BodyCanvas(BodyEditor editor) {
        this.editor = editor;
        setName("body canvas");
        setFocusable(true);
        setOpaque(true);
        setBackground(Color.WHITE);
        setPreferredSize(new Dimension(760, 480));
        pointer = new CanvasPointer(this, editor);
        addMouseListener(pointer);
        addMouseMotionListener(pointer);
        addMouseWheelListener(pointer);
        editor.addListener(this::repaint);
    }

    /** Says {@code text} on the window's hint line. */
    void hint(String text) {
        hint.accept(text);
    }

    void onHint(Consumer<String> shown) {
        hint = shown;
    }

    Tool tool() {
        return tool;
    }

    void setTool(Tool chosen) {
        tool = chosen;
        setCursor(Cursor.getPredefinedCursor(chosen == Tool.SELECT ? Cursor.DEFAULT_CURSOR : Cursor.CROSSHAIR_CURSOR));
        hint.accept(switch (chosen) {
            case SELECT -> "Select: click a part or joint (Shift: several), drag to move; drag on empty ground to"
                    + " select a box of parts";
            case PART -> "Add part: drag a box";
            case JOINT -> "Add joint: click its point in the gap between the two selected parts";
        });
        repaint();
    }

    boolean snapping() {
        return snapping;
    }

    void setSnapping(boolean on) {
        snapping = on;
        repaint();
    }

    int gridStep() {
        return gridStep;
    }

    void setGridStep(int step) {
        gridStep = step;
        repaint();
    }

    /** The pose a try-out ended in, drawn faintly over the body, or null for none. */
    void showGhost(Pose pose) {
        ghost = pose;
        repaint();
    }

    // ---- view -------------------------------------------------------------------------------

    double scale() {
        return scale;
    }

    /** Zooms by {@code factor} keeping the arena point under screen point (sx, sy) in place. */
    void zoomBy(double factor, double sx, double sy) {
        double next = Math.max(0.25, Math.min(40, scale * factor));
        double ax = originX + sx / scale;
        double ay = originY + sy / scale;
        scale = next;
        originX = ax - sx / scale;
        originY = ay - sy / scale;
        repaint();
    }

    void zoomBy(double factor) {
        zoomBy(factor, getWidth() / 2.0, getHeight() / 2.0);
    }

    /** Pans by (dx, dy) screen pixels. */
    void panBy(double dx, double dy) {
        originX -= dx / scale;
        originY -= dy / scale;
        repaint();
    }

    /** Zooms and pans so that the whole body (or the arena's corner by the wall, when empty) fills the view. */
    void fit() {
        List<Part> parts = editor.draft().parts();
        double left = -400;
        double right = -150;
        double top = 60;
        double bottom = 200;
        if (!parts.isEmpty()) {
            left = Double.POSITIVE_INFINITY;
            right = Double.NEGATIVE_INFINITY;
            top = Double.POSITIVE_INFINITY;
            bottom = BodyDefinition.GROUND_TOP_Y_PX + 10;
            for (Part p : parts) {
                if (Double.isFinite(p.xPx()) && Double.isFinite(p.yPx()) && Double.isFinite(p.halfExtentX())
                        && Double.isFinite(p.halfExtentY())) {
                    left = Math.min(left, p.xPx() - p.halfExtentX());
                    right = Math.max(right, p.xPx() + p.halfExtentX());
                    top = Math.min(top, p.yPx() - p.halfExtentY());
                    bottom = Math.max(bottom, p.yPx() + p.halfExtentY());
                }
            }
            if (!Double.isFinite(left)) {
                left = -400;
                right = -150;
                top = 60;
            }
            double margin = Math.max(20, 0.25 * Math.max(right - left, bottom - top));
            left -= margin;
            right += margin;
            top -= margin;
            bottom += margin / 2;
        }
        int width = Math.max(getWidth(), getPreferredSize().width);
        int height = Math.max(getHeight(), getPreferredSize().height);
        if (getWidth() > 0) {
            width = getWidth();
            height = getHeight();
        }
        scale = Math.max(0.25, Math.min(40, Math.min(width / (right - left), height / (bottom - top))));
        originX = (left + right) / 2 - width / 2.0 / scale;
        originY = (top + bottom) / 2 - height / 2.0 / scale;
        repaint();
    }

    /** The screen point of arena point (x, y). */
    Point2D.Double toScreen(double x, double y) {
        return new Point2D.Double((x - originX) * scale, (y - originY) * scale);
    }

    /** The arena point of screen point (sx, sy). */
    Point2D.Double toArena(double sx, double sy) {
        return new Point2D.Double(originX + sx / scale, originY + sy / scale);
    }

    /** An arena coordinate rounded to a whole pixel, or to the grid when snapping. */
    double snap(double value) {
        double step = snapping ? gridStep : 1;
        return Math.rint(value / step) * step;
    }

    // ---- drawing ------------------------------------------------------------------------------

    @Override
    protected void paintComponent(Graphics graphics) {
        Graphics2D g = (Graphics2D) graphics.create();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        g.setColor(getBackground());
        g.fillRect(0, 0, getWidth(), getHeight());
        paintGrid(g);
        Point2D.Double groundTop = toScreen(0, BodyDefinition.GROUND_TOP_Y_PX);
        g.setColor(GROUND);
        g.fillRect(0, (int) Math.round(groundTop.y), getWidth(), getHeight());
        Point2D.Double wall = toScreen(BodyDefinition.WALL_FACE_X_PX, 0);
        g.setColor(WALL);
        g.fillRect(0, 0, (int) Math.round(wall.x), getHeight());
        BodyDraft draft = editor.draft();
        Optional<Problem> problem = draft.problem();
        Selection selection = editor.selection();
        for (int i = 0; i < draft.parts().size(); i++) {
            Path2D outline = outline(draft.parts().get(i));
            if (outline == null) {
                continue;
            }
            g.setColor(i == draft.tracked() ? TRACKED : PART);
            g.fill(outline);
            boolean fault = problem.isPresent() && problem.get().element() == Problem.Element.PART
                    && problem.get().index() == i;
            g.setStroke(new BasicStroke(fault || selection.hasPart(i) ? 2.5f : 1f));
            g.setColor(fault ? FAULT : selection.hasPart(i) ? SELECTED : Color.DARK_GRAY);
            g.draw(outline);
            label(g, draft.parts().get(i), outline);
        }
        for (int j = 0; j < draft.joints().size(); j++) {
            paintJoint(g, draft, j, problem.isPresent() && problem.get().element() == Problem.Element.JOINT
                    && problem.get().index() == j, selection.hasJoint(j));
        }
        if (ghost != null && ghost.parts() == draft.parts().size()) {
            g.setColor(new Color(0x80404040, true));
            g.setStroke(new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10, new float[] {4, 3}, 0));
            for (int i = 0; i < ghost.parts(); i++) {
                Part p = draft.parts().get(i);
                Path2D shape = outline(new Part(p.name(), p.widthPx(), p.heightPx(), ghost.xPx(i), ghost.yPx(i),
                        ghost.angle(i), p.density()));
                if (shape != null) {
                    g.draw(shape);
                }
            }
        }
        paintHandles(g, draft, selection);
        pointer.paintBox(g);
        g.dispose();
    }

    /** A part's name across it, where it fits (unturned parts only, and the tracked one marked). */
    private void label(Graphics2D g, Part part, Path2D outline) {
        String text = part.name();
        FontMetrics metrics = g.getFontMetrics();
        Rectangle box = outline.getBounds();
        int width = metrics.stringWidth(text);
        if (width + 4 > box.width || metrics.getAscent() + 2 > box.height) {
            return;
        }
        g.setColor(Color.BLACK);
        g.drawString(text, box.x + (box.width - width) / 2, box.y + (box.height + metrics.getAscent()) / 2 - 1);
    }

    private void paintGrid(Graphics2D g) {
        double step = gridStep;
        while (step * scale < 6) {
            step *= 2;
        }
        g.setColor(GRID);
        g.setStroke(new BasicStroke(1f));
        Point2D.Double topLeft = toArena(0, 0);
        Point2D.Double bottomRight = toArena(getWidth(), getHeight());
        for (double x = Math.floor(topLeft.x / step) * step; x <= bottomRight.x; x += step) {
            int sx = (int) Math.round(toScreen(x, 0).x);
            g.drawLine(sx, 0, sx, getHeight());
        }
        for (double y = Math.floor(topLeft.y / step) * step; y <= bottomRight.y; y += step) {
            int sy = (int) Math.round(toScreen(0, y).y);
            g.drawLine(0, sy, getWidth(), sy);
        }
    }

    private void paintJoint(Graphics2D g, BodyDraft draft, int j, boolean fault, boolean selected) {
        Joint joint = draft.joints().get(j);
        if (!Double.isFinite(joint.xPx()) || !Double.isFinite(joint.yPx())) {
            return;
        }
        Point2D.Double point = toScreen(joint.xPx(), joint.yPx());
        g.setStroke(new BasicStroke(1.5f));
        g.setColor(fault ? FAULT : selected ? SELECTED : Color.BLACK);
        for (int side : new int[] {joint.partA(), joint.partB()}) {
            if (side >= 0 && side < draft.parts().size() && Double.isFinite(draft.parts().get(side).xPx())) {
                double[] end = draft.parts().get(side).nearestPoint(joint.xPx(), joint.yPx());
                Point2D.Double e = toScreen(end[0], end[1]);
                g.drawLine((int) Math.round(point.x), (int) Math.round(point.y), (int) Math.round(e.x),
                        (int) Math.round(e.y));
            }
        }
        int r = fault || selected ? 5 : 4;
        g.setColor(fault ? FAULT : selected ? SELECTED : new Color(0xF2C14E));
        g.fillOval((int) Math.round(point.x) - r, (int) Math.round(point.y) - r, 2 * r, 2 * r);
        g.setColor(fault ? FAULT : Color.BLACK);
        g.setStroke(new BasicStroke(fault ? 2.5f : 1f));
        g.drawOval((int) Math.round(point.x) - r, (int) Math.round(point.y) - r, 2 * r, 2 * r);
    }

    private void paintHandles(Graphics2D g, BodyDraft draft, Selection selection) {
        if (selection.parts().size() != 1 || !selection.joints().isEmpty()) {
            return;
        }
        Part part = draft.parts().get(selection.parts().get(0));
        if (outline(part) == null) {
            return;
        }
        g.setStroke(new BasicStroke(1f));
        for (Point2D.Double corner : corners(part)) {
            g.setColor(Color.WHITE);
            g.fillRect((int) Math.round(corner.x) - HANDLE, (int) Math.round(corner.y) - HANDLE, 2 * HANDLE, 2 * HANDLE);
            g.setColor(SELECTED);
            g.drawRect((int) Math.round(corner.x) - HANDLE, (int) Math.round(corner.y) - HANDLE, 2 * HANDLE, 2 * HANDLE);
        }
        Point2D.Double end = rotateHandle(part);
        Point2D.Double centreEnd = toScreen(part.outOfFrame(part.xPx(), part.yPx(), part.widthPx() / 2, 0)[0],
                part.outOfFrame(part.xPx(), part.yPx(), part.widthPx() / 2, 0)[1]);
        g.drawLine((int) Math.round(centreEnd.x), (int) Math.round(centreEnd.y), (int) Math.round(end.x),
                (int) Math.round(end.y));
        g.setColor(Color.WHITE);
        g.fillOval((int) Math.round(end.x) - HANDLE, (int) Math.round(end.y) - HANDLE, 2 * HANDLE, 2 * HANDLE);
        g.setColor(SELECTED);
        g.drawOval((int) Math.round(end.x) - HANDLE, (int) Math.round(end.y) - HANDLE, 2 * HANDLE, 2 * HANDLE);
    }

    /** A part's outline on the screen, or null if it cannot be drawn (a position or size not finite). */
    Path2D outline(Part part) {
        double[] c = part.corners();
        for (double v : c) {
            if (!Double.isFinite(v) || Math.abs(v) > 1e7) {
                return null;
            }
        }
        Path2D.Double path = new Path2D.Double();
        for (int k = 0; k < 4; k++) {
            Point2D.Double s = toScreen(c[2 * k], c[2 * k + 1]);
            if (k == 0) {
                path.moveTo(s.x, s.y);
            } else {
                path.lineTo(s.x, s.y);
            }
        }
        path.closePath();
        return path;
    }

    /** A part's corners on the screen, in {@link Part#corners}'s order. */
    List<Point2D.Double> corners(Part part) {
        double[] c = part.corners();
        List<Point2D.Double> corners = new ArrayList<>();
        for (int k = 0; k < 4; k++) {
            corners.add(toScreen(c[2 * k], c[2 * k + 1]));
        }
        return corners;
    }

    /** Where the turning handle of a part is on the screen: beyond its head (+x) end. */
    Point2D.Double rotateHandle(Part part) {
        double[] end = part.outOfFrame(part.xPx(), part.yPx(), part.widthPx() / 2 + ROTATE_REACH / scale, 0);
        return toScreen(end[0], end[1]);
    }
}
