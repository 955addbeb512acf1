package net.geneticreanimation.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Component;
import java.awt.Container;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.Insets;
import java.awt.event.FocusEvent;
import java.awt.event.FocusListener;
import java.awt.event.KeyEvent;
import javax.swing.AbstractButton;
import javax.swing.BorderFactory;
import javax.swing.InputMap;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JList;
import javax.swing.JSlider;
import javax.swing.KeyStroke;
import javax.swing.border.Border;
import javax.swing.text.JTextComponent;

/**
 * Makes the keyboard's focus plain to see and to use: every control that takes the focus
 * (fields, check boxes, lists, the seek bar) gets a ring 2 px wide, drawn only while it has
 * the focus (room for it is kept always, so nothing moves when the focus does), and a check
 * box ticks on Enter as on Space. Confined to the Event Dispatch Thread.
 */
final class FocusCues {
    static final Color RING = new Color(255, 190, 40);
    private static final int WIDTH_PX = 2;
    private static final String INSTALLED = "focusRing";

    private FocusCues() {
    }

    /** Installs the cues on every control under {@code root}. */
    static void install(Container root) {
        for (Component child : root.getComponents()) {
            if (child instanceof JComponent c && c.isFocusable() && c.getClientProperty(INSTALLED) == null
                    && takesARing(c)) {
                ring(c);
            }
            if (child instanceof JCheckBox box) {
                InputMap keys = box.getInputMap(JComponent.WHEN_FOCUSED);
                keys.put(KeyStroke.getKeyStroke(KeyEvent.VK_ENTER, 0), "pressed");
                keys.put(KeyStroke.getKeyStroke(KeyEvent.VK_ENTER, 0, true), "released");
            }
            if (child instanceof Container inner) {
                install(inner);
            }
        }
    }

    private static boolean takesARing(JComponent c) {
        return c instanceof JTextComponent || c instanceof AbstractButton || c instanceof JList
                || c instanceof JSlider || c instanceof JComboBox<?> box && !box.isEditable();
    }

    private static void ring(JComponent c) {
        c.putClientProperty(INSTALLED, Boolean.TRUE);
        Border own = c.getBorder();
        if (c instanceof AbstractButton button && !button.isBorderPainted() && own != null) {
            // A check box paints no border of its own: keep its room, draw only the ring.
            Insets room = own.getBorderInsets(c);
            own = BorderFactory.createEmptyBorder(room.top, room.left, room.bottom, room.right);
        }
        c.setBorder(new Ring(own == null ? BorderFactory.createEmptyBorder() : own));
        if (c instanceof AbstractButton button) {
            button.setBorderPainted(true);
        }
        c.addFocusListener(new FocusListener() {
            @Override
            public void focusGained(FocusEvent e) {
                c.repaint();
            }

            @Override
            public void focusLost(FocusEvent e) {
                c.repaint();
            }
        });
    }

    /** A component's own border inside a ring drawn while it has the focus. */
    static final class Ring implements Border {
        private final Border inside;

        Ring(Border inside) {
            this.inside = inside;
        }

        @Override
        public void paintBorder(Component c, Graphics g, int x, int y, int width, int height) {
            inside.paintBorder(c, g, x + WIDTH_PX, y + WIDTH_PX, width - 2 * WIDTH_PX, height - 2 * WIDTH_PX);
            if (c.isFocusOwner()) {
                Graphics2D g2 = (Graphics2D) g.create();
                g2.setColor(RING);
                g2.setStroke(new BasicStroke(WIDTH_PX));
                g2.drawRect(x + 1, y + 1, width - 2, height - 2);
                g2.dispose();
            }
        }

        @Override
        public Insets getBorderInsets(Component c) {
            Insets own = inside.getBorderInsets(c);
            return new Insets(own.top + WIDTH_PX, own.left + WIDTH_PX, own.bottom + WIDTH_PX, own.right + WIDTH_PX);
        }

        @Override
        public boolean isBorderOpaque() {
            return false;
        }
    }
}
