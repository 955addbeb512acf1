package net.geneticreanimation.gui;

import java.awt.event.KeyEvent;
import javax.swing.Action;
import javax.swing.KeyStroke;

/**
 * The View menu's actions that follow the model: a check box per optional view, ticked while
 * the view is shown however it came to be (a key, the menu, {@code gui --show}), and F, named
 * after the body replayed. Confined to the Event Dispatch Thread.
 */
final class ViewActions {
    private ViewActions() {
    }

    /** F: follow the animal again, named after the body replayed ("Follow the worm", "Follow the animal"). */
    static Action follow(ViewerModel model, WorldView world) {
        Action action = Shortcuts.unlessTyping("Follow the animal", KeyStroke.getKeyStroke(KeyEvent.VK_F, 0),
                e -> world.follow());
        model.addListener(new ModelListener() {
            @Override
            public void replayedChanged() {
                if (model.replayed() != null) {
                    action.putValue(Action.NAME, "Follow the " + model.replayed().config().blueprint().body().singular());
                }
            }
        });
        return action;
    }

    /** A check-box action that shows or hides {@code view}, as its registry entry says, following the model. */
    static Action toggle(ViewerModel model, View view) {
        Action action = Shortcuts.unlessTyping(view.label(), KeyStroke.getKeyStroke(view.keyCode(), 0),
                e -> model.setShown(view, !model.shows(view)));
        action.putValue(Action.SHORT_DESCRIPTION, view.tooltip());
        action.putValue(Action.SELECTED_KEY, model.shows(view));
        model.addListener(new ModelListener() {
            @Override
            public void viewsChanged() {
                action.putValue(Action.SELECTED_KEY, model.shows(view));
            }
        });
        return action;
    }
}
