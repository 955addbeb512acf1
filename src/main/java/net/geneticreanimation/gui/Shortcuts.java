package net.geneticreanimation.gui;

import java.awt.EventQueue;
import java.awt.KeyboardFocusManager;
import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;
import java.util.List;
import java.util.function.Consumer;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.JButton;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;
import javax.swing.text.JTextComponent;

/**
 * The window's actions with their keyboard shortcuts, and the menus and tool bar that show
 * them: a menu item carries its action's shortcut, so the menus list every shortcut there is.
 * Confined to the Event Dispatch Thread.
 */
final class Shortcuts {
    private Shortcuts() {
    }

    /** A named action with a shortcut. */
    static Action action(String name, KeyStroke key, Consumer<ActionEvent> body) {
        Action action = new AbstractAction(name) {
            @Override
            public void actionPerformed(ActionEvent e) {
                body.accept(e);
            }
        };
        action.putValue(Action.ACCELERATOR_KEY, key);
        return action;
    }

    /** A shortcut without modifiers, which must not fire while the user types into a settings field. */
    static Action unlessTyping(String name, KeyStroke key, Consumer<ActionEvent> body) {
        return action(name, key, e -> {
            boolean typing = KeyboardFocusManager.getCurrentKeyboardFocusManager().getFocusOwner()
                    instanceof JTextComponent text && text.isEditable();
            if (!(typing && EventQueue.getCurrentEvent() instanceof KeyEvent)) {
                body.accept(e);
            }
        });
    }

    /** A menu of {@code actions}; a null action stands for a separator. */
    static JMenu menu(String name, int mnemonic, List<Action> actions) {
        JMenu menu = new JMenu(name);
        menu.setMnemonic(mnemonic);
        for (Action action : actions) {
            if (action == null) {
                menu.addSeparator();
            } else {
                menu.add(new JMenuItem(action));
            }
        }
        return menu;
    }

    static JMenuBar menuBar(JMenu... menus) {
        JMenuBar bar = new JMenuBar();
        for (JMenu menu : menus) {
            bar.add(menu);
        }
        return bar;
    }

    /**
     * A tool bar of {@code actions} (null: a separator) whose buttons never take the keyboard
     * focus, so that Space keeps playing and pausing the replay instead of pressing a button.
     */
    static JToolBar toolBar(List<Action> actions) {
        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        for (Action action : actions) {
            if (action == null) {
                bar.addSeparator();
            } else {
                JButton button = bar.add(action);
                button.setFocusable(false);
            }
        }
        return bar;
    }
}
