package net.geneticreanimation.gui.editor.window;

import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import java.util.function.Consumer;
import javax.swing.AbstractAction;
import javax.swing.JComponent;
import javax.swing.KeyStroke;
import net.geneticreanimation.creature.BodyDefinition.Problem;
import net.geneticreanimation.gui.editor.BodyDraft;
import net.geneticreanimation.gui.editor.BodyEditor;
import net.geneticreanimation.gui.editor.Selection;

/**
 * The body editor's commands that need the canvas or say why they cannot act: duplicate,
 * mirror, mark tracked, add a joint, the grid's step, select the fault and the arrows' nudges.
 * Each edits through the {@link BodyEditor}. Confined to the Event Dispatch Thread.
 */
final class EditCommands {
    private final BodyEditor editor;
    private final BodyCanvas canvas;
    private final Consumer<String> hint;

    /** @param hint shows a line on the status line: why a command did nothing, or what it changed */
    EditCommands(BodyEditor editor, BodyCanvas canvas, Consumer<String> hint) {
        this.editor = editor;
        this.canvas = canvas;
        this.hint = hint;
    }

    void duplicate() {
        BodyDraft before = editor.draft();
        int step = canvas.gridStep();
        editor.edit(d -> d.duplicate(editor.selection(), step, -step), b -> copies(before, editor.draft()));
    }

    void mirror() {
        BodyDraft before = editor.draft();
        if (editor.selection().parts().isEmpty()) {
            hint.accept("Mirror: select the parts to copy to the other side first");
            return;
        }
        editor.edit(d -> d.mirror(editor.selection()), b -> copies(before, editor.draft()));
    }

    /** The parts and joints {@code after} has beyond {@code before}'s: what a copy made. */
    private static Selection copies(BodyDraft before, BodyDraft after) {
        List<Integer> parts = new ArrayList<>();
        for (int i = before.parts().size(); i < after.parts().size(); i++) {
            parts.add(i);
        }
        return new Selection(parts, List.of());
    }

    /** Selects the part or joint the problem line names, if it names one. */
    void selectFault() {
        Optional<Problem> found = editor.draft().problem();
        if (found.isPresent() && found.get().element() == Problem.Element.PART
                && found.get().index() < editor.draft().parts().size()) {
            editor.select(Selection.part(found.get().index()));
        } else if (found.isPresent() && found.get().element() == Problem.Element.JOINT) {
            editor.select(Selection.joint(found.get().index()));
        }
    }

    void track() {
        Selection selection = editor.selection();
        if (selection.parts().size() == 1) {
            editor.edit(d -> d.track(selection.parts().get(0)));
        } else {
            hint.accept("Mark tracked: select one part first");
        }
    }

    void addJoint() {
        if (editor.selection().parts().size() != 2) {
            hint.accept("Add joint: select two parts first (Shift+click the second)");
            return;
        }
        canvas.setTool(BodyCanvas.Tool.JOINT);
    }

    void gridStep(int direction) {
        int[] steps = {1, 2, 5, 10, 20, 50};
        int k = Arrays.binarySearch(steps, canvas.gridStep());
        k = Math.max(0, Math.min(steps.length - 1, (k < 0 ? -k - 1 : k) + direction));
        canvas.setGridStep(steps[k]);
        hint.accept("Grid step " + steps[k] + " px");
    }

    /** Arrows move the selection by a pixel, Shift+arrows by a grid step; not while typing. */
    void bindNudges() {
        int[][] arrows = {{KeyEvent.VK_LEFT, -1, 0}, {KeyEvent.VK_RIGHT, 1, 0}, {KeyEvent.VK_UP, 0, -1},
            {KeyEvent.VK_DOWN, 0, 1}};
        for (int[] arrow : arrows) {
            for (boolean shifted : new boolean[] {false, true}) {
                String name = "nudge " + arrow[0] + (shifted ? " shifted" : "");
                KeyStroke stroke = KeyStroke.getKeyStroke(arrow[0], shifted ? InputEvent.SHIFT_DOWN_MASK : 0);
                canvas.getInputMap(JComponent.WHEN_FOCUSED).put(stroke, name);
                canvas.getActionMap().put(name, new AbstractAction() {
                    @Override
                    public void actionPerformed(ActionEvent e) {
                        int step = shifted ? canvas.gridStep() : 1;
                        editor.edit(d -> d.move(editor.selection(), arrow[1] * step, arrow[2] * step));
                    }
                });
            }
        }
    }

    /** The element at fault, as the problem list names it. */
    static String where(BodyDraft draft, Problem problem) {
        return switch (problem.element()) {
            case PART -> problem.index() < draft.parts().size() ? "Part " + draft.parts().get(problem.index()).name()
                    + ": " : "Parts: ";
            case JOINT -> "Joint " + draft.joints().get(problem.index()).name() + ": ";
            case TRACK -> "Track: ";
            case BODY -> "Body: ";
        };
    }
}
