package net.geneticreanimation.gui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Optional;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

class BodyEditorTest {
    @Test
    void everyEditOfAHundredAndMoreIsUndoneAndRedone() {
        BodyEditor editor = new BodyEditor(BodyDraft.empty("b"), Optional.empty());
        editor.edit(d -> d.addPart(20, 10, -300, 100));
        BodyDraft first = editor.draft();
        for (int k = 0; k < 150; k++) {
            editor.edit(d -> d.move(Selection.part(0), 0, 0.5));
        }
        BodyDraft last = editor.draft();

        for (int k = 0; k < 151; k++) {
            editor.undo();
        }
        assertThat(editor.draft()).isEqualTo(BodyDraft.empty("b"));
        assertThat(editor.canUndo()).isFalse();
        editor.redo();
        assertThat(editor.draft()).isEqualTo(first);
        for (int k = 0; k < 150; k++) {
            editor.redo();
        }
        assertThat(editor.draft()).isEqualTo(last);
        assertThat(last.parts().get(0).yPx()).isEqualTo(175);
    }

    @Test
    void aGestureIsOneEdit() {
        BodyEditor editor = new BodyEditor(BodyDraft.empty("b").addPart(20, 10, -300, 100), Optional.empty());
        for (int k = 1; k <= 10; k++) {
            editor.gesture(editor.draft().placePart(0, -300 + k, 100));
        }
        editor.endGesture();

        editor.undo();

        assertThat(editor.draft().parts().get(0).xPx()).isEqualTo(-300);
        assertThat(editor.canUndo()).isFalse();
    }

    @Test
    void aNewEditForgetsWhatCouldBeRedone() {
        BodyEditor editor = new BodyEditor(BodyDraft.empty("b"), Optional.empty());
        editor.edit(d -> d.addPart(20, 10, -300, 100));
        editor.undo();
        editor.edit(d -> d.addPart(10, 10, -200, 100));

        assertThat(editor.canRedo()).isFalse();
    }

    @Test
    void anEditThatChangesNothingIsNoStep() {
        BodyEditor editor = new BodyEditor(BodyDraft.empty("b"), Optional.empty());
        AtomicInteger changes = new AtomicInteger();
        editor.addListener(changes::incrementAndGet);

        editor.edit(d -> d.move(Selection.NONE, 1, 1));

        assertThat(editor.canUndo()).isFalse();
        assertThat(changes).hasValue(0);
    }

    @Test
    void undoKeepsOnlyTheSelectionThatStillExists() {
        BodyEditor editor = new BodyEditor(BodyDraft.empty("b"), Optional.empty());
        editor.edit(d -> d.addPart(20, 10, -300, 100));
        editor.select(Selection.part(0));

        editor.undo();

        assertThat(editor.selection()).isEqualTo(Selection.NONE);
    }
}
