package net.geneticreanimation.gui.editor.window;

import java.awt.KeyboardFocusManager;
import java.awt.event.ActionEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.JButton;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;
import javax.swing.text.JTextComponent;

/**
 * The body editor's actions, each with its key, made and kept here so that the menus and the
 * tool bar find them by name. Confined to the Event Dispatch Thread.
 */
final class EditorActions {
    private final List<Action> actions = new ArrayList<>();

    /** The action named {@code name}. */
    Action named(String name) {
        return actions.stream().filter(a -> name.equals(a.getValue(Action.NAME))).findFirst().orElseThrow();
    }

    /** A menu of {@code items}; a null item stands for a separator. */
    static JMenu menu(String name, int mnemonic, List<Action> items) {
        JMenu menu = new JMenu(name);
        menu.setMnemonic(mnemonic);
        for (Action action : items) {
            if (action == null) {
                menu.addSeparator();
            } else {
                menu.add(new JMenuItem(action));
            }
        }
        return menu;
    }

    /** A named action with a shortcut. */
    Action action(String name, KeyStroke key, Consumer<ActionEvent> body) {
        Action action = new AbstractAction(name) {
            @Override
            public void actionPerformed(ActionEvent e) {
                body.accept(e);
            }
        };
        action.putValue(Action.ACCELERATOR_KEY, key);
        actions.add(action);
        return action;
    }

    /** An action whose key does nothing while a text field has the focus (the key is the field's then). */
    Action unlessTyping(String name, KeyStroke key, Consumer<ActionEvent> body) {
        return action(name, key, e -> {
            boolean typing = KeyboardFocusManager.getCurrentKeyboardFocusManager().getFocusOwner()
                    instanceof JTextComponent;
            if (!typing || e.getSource() instanceof JMenuItem || e.getSource() instanceof JButton) {
                body.accept(e);
            }
        });
    }

    /** A tool bar of {@code items} (null: a separator), named shorter than in the menus, whose buttons never take the focus. */
    static JToolBar toolBar(List<Action> items) {
        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        for (Action action : items) {
            if (action == null) {
                bar.addSeparator();
            } else {
                JButton button = bar.add(action);
                button.setFocusable(false);
                button.setText(((String) action.getValue(Action.NAME)).replace(" (drag a box)", "")
                        .replace(" between the two selected parts", "").replace(" to the other side", ""));
            }
        }
        return bar;
    }
}
