package net.geneticreanimation.gui.editor;

import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Function;
import java.util.function.UnaryOperator;
import net.geneticreanimation.creature.BodyDefinition.Problem;

/**
 * What the body editor's window shows and changes, with no widget: the {@link BodyDraft}, what
 * is selected, the file it came from, and the edits to undo and redo ({@link #UNDO_STEPS} of
 * them). An edit is one command on the draft; a gesture (a drag) changes the draft many times
 * and is one edit when it ends. Listeners hear of every change.
 *
 * <p>Confined to one thread (the window's Event Dispatch Thread); not thread-safe.
 */
public final class BodyEditor {
    /** How many edits can be undone; the oldest are forgotten beyond it. */
    public static final int UNDO_STEPS = 1000;

    /** Told after every change of the draft, the selection or the file. */
    @FunctionalInterface
    public interface Listener {
        void changed();
    }

    private final Deque<BodyDraft> undo = new ArrayDeque<>();
    private final Deque<BodyDraft> redo = new ArrayDeque<>();
    private final List<Listener> listeners = new ArrayList<>();
    private BodyDraft draft;
    private Selection selection = Selection.NONE;
    private Optional<Path> file;
    private BodyDraft saved;
    /** The draft before the gesture in progress, or null when none is. */
    private BodyDraft gestureStart;

    public BodyEditor(BodyDraft draft, Optional<Path> file) {
        this.draft = Objects.requireNonNull(draft, "draft");
        this.file = Objects.requireNonNull(file, "file");
        this.saved = file.isPresent() ? draft : null;
    }

    public void addListener(Listener listener) {
        listeners.add(listener);
    }

    public BodyDraft draft() {
        return draft;
    }

    public Selection selection() {
        return selection;
    }

    public Optional<Path> file() {
        return file;
    }

    public Optional<Problem> problem() {
        return draft.problem();
    }

    /** Whether the draft differs from what was last opened or saved (a new body: whether it has anything). */
    public boolean unsaved() {
        return saved == null ? !draft.parts().isEmpty() : !saved.equals(draft);
    }

    public boolean canUndo() {
        return !undo.isEmpty();
    }

    public boolean canRedo() {
        return !redo.isEmpty();
    }

    /** One edit: the draft becomes {@code command}'s, undoably (nothing happens if it is the same). */
    public void edit(UnaryOperator<BodyDraft> command) {
        endGesture();
        BodyDraft next = command.apply(draft);
        if (next.equals(draft)) {
            return;
        }
        remember(draft);
        redo.clear();
        draft = next;
        selection = selection.within(draft);
        fire();
    }

    /** One edit that also selects: {@code select} is told the draft before and gives the new selection. */
    public void edit(UnaryOperator<BodyDraft> command, Function<BodyDraft, Selection> select) {
        BodyDraft before = draft;
        edit(command);
        if (draft != before) {
            selection = select.apply(before).within(draft);
            fire();
        }
    }

    /** A gesture's latest draft: shown at once, undone as one edit with the gesture's other changes. */
    public void gesture(BodyDraft next) {
        if (gestureStart == null) {
            gestureStart = draft;
        }
        draft = next;
        fire();
    }

    /** Ends the gesture in progress, if any, as one edit. */
    public void endGesture() {
        if (gestureStart == null) {
            return;
        }
        BodyDraft start = gestureStart;
        gestureStart = null;
        if (!start.equals(draft)) {
            remember(start);
            redo.clear();
        }
        selection = selection.within(draft);
        fire();
    }

    private void remember(BodyDraft before) {
        undo.push(before);
        while (undo.size() > UNDO_STEPS) {
            undo.removeLast();
        }
    }

    public void undo() {
        endGesture();
        if (undo.isEmpty()) {
            return;
        }
        redo.push(draft);
        draft = undo.pop();
        selection = selection.within(draft);
        fire();
    }

    public void redo() {
        endGesture();
        if (redo.isEmpty()) {
            return;
        }
        undo.push(draft);
        draft = redo.pop();
        selection = selection.within(draft);
        fire();
    }

    public void select(Selection chosen) {
        selection = chosen.within(draft);
        fire();
    }

    /** Every part and joint selected. */
    public void selectAll() {
        List<Integer> parts = new ArrayList<>();
        for (int i = 0; i < draft.parts().size(); i++) {
            parts.add(i);
        }
        List<Integer> joints = new ArrayList<>();
        for (int j = 0; j < draft.joints().size(); j++) {
            joints.add(j);
        }
        select(new Selection(parts, joints));
    }

    /** The draft was written to {@code target}, and is now {@code written} (named after it): not undoable. */
    public void saved(Path target, BodyDraft written) {
        endGesture();
        file = Optional.of(target);
        draft = written;
        saved = written;
        fire();
    }

    private void fire() {
        for (Listener listener : List.copyOf(listeners)) {
            listener.changed();
        }
    }
}
