package net.geneticreanimation.gui.editor.window;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Point;
import java.awt.event.InputEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.util.ArrayList;
import java.util.List;
import javax.swing.SwingUtilities;
import net.geneticreanimation.creature.BodyDefinition.Joint;
import net.geneticreanimation.creature.BodyDefinition.Part;
import net.geneticreanimation.gui.editor.BodyDraft;
import net.geneticreanimation.gui.editor.BodyEditor;
import net.geneticreanimation.gui.editor.Selection;
import net.geneticreanimation.gui.editor.window.BodyCanvas.Tool;

/**
 * What the pointer does on the {@link BodyCanvas}: each press starts a gesture (move, resize,
 * turn, a joint's point, a new part, a box of selection, a pan) and each release ends it as one
 * edit. Confined to the Event Dispatch Thread.
 */
final class CanvasPointer extends MouseAdapter {
    private enum Gesture { NONE, MOVE, RESIZE, ROTATE, JOINT, NEW_PART, BOX, PAN }

    private final BodyCanvas canvas;
    private final BodyEditor editor;
    private Gesture gesture = Gesture.NONE;
    private Point press;
    private Point last;
    private Point2D.Double pressArena;
    private BodyDraft start;
    private int index;
    private int corner;

    CanvasPointer(BodyCanvas canvas, BodyEditor editor) {
        this.canvas = canvas;
        this.editor = editor;
    }

    @Override
    public void mousePressed(MouseEvent e) {
        canvas.requestFocusInWindow();
        press = e.getPoint();
        last = press;
        pressArena = canvas.toArena(press.x, press.y);
        start = editor.draft();
        if (SwingUtilities.isMiddleMouseButton(e) || SwingUtilities.isRightMouseButton(e)) {
            gesture = Gesture.PAN;
            return;
        }
        boolean adding = (e.getModifiersEx() & (InputEvent.SHIFT_DOWN_MASK | InputEvent.CTRL_DOWN_MASK)) != 0;
        Selection selection = editor.selection();
        if (canvas.tool() == Tool.JOINT) {
            placeJoint();
            return;
        }
        if (canvas.tool() == Tool.SELECT && selection.parts().size() == 1 && selection.joints().isEmpty()) {
            Part part = start.parts().get(selection.parts().get(0));
            if (canvas.outline(part) != null) {
                if (canvas.rotateHandle(part).distance(press) <= BodyCanvas.HANDLE + 2) {
                    gesture = Gesture.ROTATE;
                    index = selection.parts().get(0);
                    return;
                }
                List<Point2D.Double> corners = canvas.corners(part);
                for (int k = 0; k < 4; k++) {
                    if (corners.get(k).distance(press) <= BodyCanvas.HANDLE + 2) {
                        gesture = Gesture.RESIZE;
                        index = selection.parts().get(0);
                        corner = k;
                        return;
                    }
                }
            }
        }
        int joint = jointAt(press);
        int part = partAt(press);
        if (canvas.tool() == Tool.SELECT && joint >= 0) {
            editor.select(adding ? selection.toggleJoint(joint) : selection.hasJoint(joint) ? selection
                    : Selection.joint(joint));
            gesture = Gesture.JOINT;
            index = joint;
        } else if (canvas.tool() == Tool.SELECT && part >= 0) {
            if (adding) {
                editor.select(selection.togglePart(part));
            } else if (!selection.hasPart(part)) {
                editor.select(Selection.part(part));
            }
            gesture = editor.selection().hasPart(part) ? Gesture.MOVE : Gesture.NONE;
        } else if (canvas.tool() == Tool.PART) {
            gesture = Gesture.NEW_PART;
        } else {
            if (!adding) {
                editor.select(Selection.NONE);
            }
            gesture = Gesture.BOX;
        }
    }

    private void placeJoint() {
        Selection selection = editor.selection();
        gesture = Gesture.NONE;
        if (selection.parts().size() != 2) {
            canvas.hint("Add joint: select two parts first (Shift+click the second)");
            canvas.setTool(Tool.SELECT);
            return;
        }
        int a = selection.parts().get(0);
        int b = selection.parts().get(1);
        double x = Math.rint(pressArena.x);
        double y = Math.rint(pressArena.y);
        editor.edit(d -> d.addJoint(a, b, x, y), before -> Selection.joint(before.joints().size()));
        canvas.setTool(Tool.SELECT);
    }

    @Override
    public void mouseDragged(MouseEvent e) {
        Point now = e.getPoint();
        Point2D.Double at = canvas.toArena(now.x, now.y);
        switch (gesture) {
            case PAN -> canvas.panBy(now.x - last.x, now.y - last.y);
            case MOVE -> editor.gesture(start.move(editor.selection(), canvas.snap(at.x - pressArena.x),
                    canvas.snap(at.y - pressArena.y)));
            case JOINT -> {
                Joint joint = start.joints().get(index);
                editor.gesture(start.placeJoint(index, Math.rint(joint.xPx() + at.x - pressArena.x),
                        Math.rint(joint.yPx() + at.y - pressArena.y)));
            }
            case ROTATE -> {
                Part part = start.parts().get(index);
                double angle = Math.atan2(at.y - part.yPx(), at.x - part.xPx());
                double step = canvas.snapping() ? Math.PI / 36 : 0.01;
                angle = Math.rint(angle / step) * step;
                angle = Math.round(angle * 100) / 100.0;
                if (angle <= -Math.PI) {
                    angle += 2 * Math.PI;
                }
                editor.gesture(start.rotatePart(index, Math.min(angle, Math.PI)));
            }
            case RESIZE -> editor.gesture(resized(at));
            default -> {
            }
        }
        last = now;
        canvas.repaint();
    }

    /** The part dragged by a corner: the opposite corner stays, the size is whole pixels (or grid steps). */
    private BodyDraft resized(Point2D.Double at) {
        Part part = start.parts().get(index);
        double[] signs = {-1, -1, 1, -1, 1, 1, -1, 1};
        double sx = signs[2 * corner];
        double sy = signs[2 * corner + 1];
        double[] fixed = part.outOfFrame(part.xPx(), part.yPx(), -sx * part.widthPx() / 2,
                -sy * part.heightPx() / 2);
        double[] local = part.intoFrame(at.x - fixed[0], at.y - fixed[1]);
        double width = Math.max(1, canvas.snap(Math.abs(local[0])));
        double height = Math.max(1, canvas.snap(Math.abs(local[1])));
        double[] centre = part.outOfFrame(fixed[0], fixed[1], sx * width / 2, sy * height / 2);
        double cx = Math.rint(centre[0] * 2) / 2;
        double cy = Math.rint(centre[1] * 2) / 2;
        return start.resizePart(index, width, height).placePart(index, cx, cy);
    }

    @Override
    public void mouseReleased(MouseEvent e) {
        Point2D.Double at = canvas.toArena(e.getX(), e.getY());
        switch (gesture) {
            case NEW_PART -> {
                double x0 = canvas.snap(Math.min(pressArena.x, at.x));
                double x1 = canvas.snap(Math.max(pressArena.x, at.x));
                double y0 = canvas.snap(Math.min(pressArena.y, at.y));
                double y1 = canvas.snap(Math.max(pressArena.y, at.y));
                if (x1 > x0 && y1 > y0) {
                    editor.edit(d -> d.addPart(x1 - x0, y1 - y0, (x0 + x1) / 2, (y0 + y1) / 2),
                            before -> Selection.part(before.parts().size()));
                }
            }
            case BOX -> selectBox(at);
            default -> editor.endGesture();
        }
        gesture = Gesture.NONE;
        canvas.repaint();
    }

    private void selectBox(Point2D.Double at) {
        double x0 = Math.min(pressArena.x, at.x);
        double x1 = Math.max(pressArena.x, at.x);
        double y0 = Math.min(pressArena.y, at.y);
        double y1 = Math.max(pressArena.y, at.y);
        BodyDraft draft = editor.draft();
        List<Integer> parts = new ArrayList<>(editor.selection().parts());
        for (int i = 0; i < draft.parts().size(); i++) {
            Part p = draft.parts().get(i);
            if (p.xPx() >= x0 && p.xPx() <= x1 && p.yPx() >= y0 && p.yPx() <= y1) {
                parts.add(i);
            }
        }
        List<Integer> joints = new ArrayList<>(editor.selection().joints());
        for (int j = 0; j < draft.joints().size(); j++) {
            Joint k = draft.joints().get(j);
            if (k.xPx() >= x0 && k.xPx() <= x1 && k.yPx() >= y0 && k.yPx() <= y1) {
                joints.add(j);
            }
        }
        if (x1 > x0 || y1 > y0) {
            editor.select(new Selection(parts, joints));
        }
    }

    @Override
    public void mouseWheelMoved(MouseWheelEvent e) {
        canvas.zoomBy(Math.pow(1.15, -e.getPreciseWheelRotation()), e.getX(), e.getY());
    }

    void paintBox(Graphics2D g) {
        if ((gesture != Gesture.NEW_PART && gesture != Gesture.BOX) || press == null || last == null) {
            return;
        }
        g.setStroke(new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10, new float[] {4, 3}, 0));
        g.setColor(gesture == Gesture.NEW_PART ? BodyCanvas.SELECTED : Color.GRAY);
        if (gesture == Gesture.NEW_PART) {
            Point2D.Double at = canvas.toArena(last.x, last.y);
            Point2D.Double a = canvas.toScreen(canvas.snap(Math.min(pressArena.x, at.x)), canvas.snap(Math.min(pressArena.y, at.y)));
            Point2D.Double b = canvas.toScreen(canvas.snap(Math.max(pressArena.x, at.x)), canvas.snap(Math.max(pressArena.y, at.y)));
            g.drawRect((int) Math.round(a.x), (int) Math.round(a.y), (int) Math.round(b.x - a.x),
                    (int) Math.round(b.y - a.y));
        } else {
            g.drawRect(Math.min(press.x, last.x), Math.min(press.y, last.y), Math.abs(last.x - press.x),
                    Math.abs(last.y - press.y));
        }
    }

    /** The part under screen point p, the last drawn first, or −1. */
    private int partAt(Point p) {
        BodyDraft draft = editor.draft();
        for (int i = draft.parts().size() - 1; i >= 0; i--) {
            Path2D outline = canvas.outline(draft.parts().get(i));
            if (outline != null && outline.contains(p.x, p.y)) {
                return i;
            }
        }
        return -1;
    }

    /** The joint whose point is within a few screen pixels of p, or −1. */
    private int jointAt(Point p) {
        BodyDraft draft = editor.draft();
        for (int j = draft.joints().size() - 1; j >= 0; j--) {
            Joint joint = draft.joints().get(j);
            Point2D.Double s = canvas.toScreen(joint.xPx(), joint.yPx());
            if (s.distance(p) <= 6) {
                return j;
            }
        }
        return -1;
    }
}
