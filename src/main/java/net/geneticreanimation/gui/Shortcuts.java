package net.geneticreanimation.gui;

import java.awt.Component;
import java.awt.Container;
import java.awt.EventQueue;
import java.awt.KeyboardFocusManager;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import javax.swing.AbstractAction;
import javax.swing.AbstractButton;
import javax.swing.Action;
import javax.swing.InputMap;
import javax.swing.JComponent;
import javax.swing.JButton;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JRootPane;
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

    /** A named action with a shortcut and a tooltip. */
    static Action action(String name, KeyStroke key, Consumer<ActionEvent> body, String description) {
        Action action = action(name, key, body);
        action.putValue(Action.SHORT_DESCRIPTION, description);
        return action;
    }

    /** The action's keys besides its menu's accelerator (a {@code KeyStroke[]}), e.g. the numpad's +. */
    static final String OTHER_KEYS = "otherKeys";

    /** {@code action}, also fired by {@code keys} wherever the focus is (once {@link #bindOtherKeys} is called). */
    static Action withOtherKeys(Action action, KeyStroke... keys) {
        action.putValue(OTHER_KEYS, keys.clone());
        return action;
    }

    /** Binds the {@link #OTHER_KEYS} of {@code actions} on the window, as a menu binds an accelerator. */
    static void bindOtherKeys(JRootPane root, List<Action> actions) {
        InputMap map = root.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW);
        for (Action action : actions) {
            if (action != null && action.getValue(OTHER_KEYS) instanceof KeyStroke[] others) {
                for (KeyStroke key : others) {
                    map.put(key, action);
                }
                root.getActionMap().put(action, action);
            }
        }
    }

    /**
     * Makes the shortcuts of {@code actions} work wherever the focus is in {@code root}: their
     * menu items bind them on the window ({@code WHEN_IN_FOCUSED_WINDOW}), which Swing asks
     * last, after the focused component and its ancestors; so every component is told to let
     * them pass, but a text field only those with Ctrl (where Home, Space, =, - and the arrows
     * edit the text), and a check box Space (which ticks it). Otherwise a list would take Home and Page Down for itself, a split pane F6
     * and Home, a button Space, and a text field Ctrl+Shift+O (which turns its text right to left).
     */
    static void reserve(Container root, List<Action> actions) {
        List<KeyStroke> keys = new ArrayList<>();
        for (Action action : actions) {
            if (action == null) {
                continue;
            }
            List<KeyStroke> all = new ArrayList<>();
            if (action.getValue(Action.ACCELERATOR_KEY) instanceof KeyStroke key) {
                all.add(key);
            }
            if (action.getValue(OTHER_KEYS) instanceof KeyStroke[] others) {
                all.addAll(List.of(others));
            }
            for (KeyStroke key : all) {
                keys.add(key);
                keys.add(KeyStroke.getKeyStroke(key.getKeyCode(), key.getModifiers(), true));
            }
        }
        reserve(root, keys);
    }

    private static void reserve(Component component, List<KeyStroke> keys) {
        if (component instanceof JTextComponent text) {
            InputMap map = text.getInputMap(JComponent.WHEN_FOCUSED);
            for (KeyStroke key : keys) {
                if ((key.getModifiers() & InputEvent.CTRL_DOWN_MASK) != 0) {
                    map.put(key, "none");
                }
            }
        } else if (component instanceof JComponent c) {
            for (int condition : new int[] {JComponent.WHEN_FOCUSED, JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT}) {
                InputMap map = c.getInputMap(condition);
                for (KeyStroke key : keys) {
                    if (!(c instanceof AbstractButton && c.isFocusable() && key.getKeyCode() == KeyEvent.VK_SPACE
                            && key.getModifiers() == 0)) {
                        map.put(key, "none");
                    }
                }
            }
        }
        if (component instanceof Container container) {
            for (Component child : container.getComponents()) {
                reserve(child, keys);
            }
        }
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
            } else if (action.getValue(Action.SELECTED_KEY) != null) {
                menu.add(new JCheckBoxMenuItem(action));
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
        // Buttons that do not fit wrap into a second row instead of vanishing.
        bar.setLayout(new WrapLayout(java.awt.FlowLayout.LEFT, 2, 1));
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
