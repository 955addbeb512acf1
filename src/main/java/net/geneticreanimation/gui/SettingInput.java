package net.geneticreanimation.gui;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JPanel;
import javax.swing.JTextField;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingType;

/**
 * The control that edits one setting in the window, read and written as the setting's text
 * (so {@link net.geneticreanimation.io.RunConfig#from} checks it as it checks a file): a text
 * field for numbers, a list for one of a few names ({@code joint}), check boxes for a list of
 * names ({@code inputs}), a check box for yes or no ({@code evolve-body}), a list of the shipped bodies that also takes a body file's path
 * ({@code body}). Confined to the Event Dispatch Thread.
 */
abstract class SettingInput {
    abstract JComponent component();

    abstract String text();

    abstract void setText(String text);

    abstract void setEditable(boolean editable);

    abstract boolean editable();

    /** The control that suits {@code setting}'s type. */
    static SettingInput of(Setting<?> setting) {
        if (setting.type() instanceof SettingType.Body) {
            return new BodyChoice(setting);
        }
        if (setting.type() instanceof SettingType.Flag) {
            return new FlagInput(setting);
        }
        if (setting.type() instanceof SettingType.Named<?, ?> named) {
            return named.list() ? new Choices(setting, named.valueNames()) : new Choice(setting, named.valueNames());
        }
        return new Text(setting);
    }

    /** Free text, checked when a run starts. */
    static final class Text extends SettingInput {
        private final JTextField field = new JTextField(8);

        Text(Setting<?> setting) {
            field.setName(setting.key());
        }

        @Override
        JComponent component() {
            return field;
        }

        @Override
        String text() {
            return field.getText().strip();
        }

        @Override
        void setText(String text) {
            field.setText(text);
        }

        @Override
        void setEditable(boolean editable) {
            field.setEditable(editable);
        }

        @Override
        boolean editable() {
            return field.isEditable();
        }
    }

    /** One of a few names, from a list: nothing else can be chosen. */
    static final class Choice extends SettingInput {
        private final JComboBox<String> list;
        /** Shown in place of the value while the setting does not apply, or null; and the value it hides. */
        private String instead;
        private String hidden;

        Choice(Setting<?> setting, List<String> names) {
            list = new JComboBox<>(names.toArray(String[]::new));
            list.setName(setting.key());
        }

        @Override
        JComponent component() {
            return list;
        }

        @Override
        String text() {
            return instead != null ? hidden : String.valueOf(list.getSelectedItem());
        }

        @Override
        void setText(String text) {
            if (instead != null) {
                hidden = text;
            } else {
                list.setSelectedItem(text);
            }
        }

        /**
         * Shows {@code words} (say "servo (the body's own)") in place of the value, which {@link
         * #text} still gives; null shows the value again.
         */
        void showInstead(String words) {
            if (java.util.Objects.equals(words, instead)) {
                return;
            }
            String value = text();
            if (instead != null) {
                list.removeItem(instead);
            }
            instead = words;
            hidden = value;
            if (words != null) {
                list.addItem(words);
                list.setSelectedItem(words);
            } else {
                list.setSelectedItem(value);
            }
        }

        /** What the list shows now. */
        String shown() {
            return String.valueOf(list.getSelectedItem());
        }

        @Override
        void setEditable(boolean editable) {
            list.setEnabled(editable);
        }

        @Override
        boolean editable() {
            return list.isEnabled();
        }
    }

    /**
     * A body: one of the shipped ones from the list, or a body file's path typed in. A run's body
     * that is a shipped one unchanged shows by its name; any other (a body file's, kept whole in
     * the run's settings) shows as an item of its own, "NAME (this run's)", which stands for the
     * whole body it was shown with.
     */
    static final class BodyChoice extends SettingInput {
        private final JComboBox<String> list;
        /** The item standing for a body that is none of the shipped ones, or null; and that body's text. */
        private String ownItem;
        private String ownText;

        BodyChoice(Setting<?> setting) {
            list = new JComboBox<>(BodyFile.SHIPPED.toArray(String[]::new));
            list.setEditable(true);
            list.setName(setting.key());
        }

        /** Tells {@code then} whenever the user chooses a body from the list or confirms one typed in. */
        void onChange(Runnable then) {
            list.addActionListener(e -> then.run());
        }

        @Override
        JComponent component() {
            return list;
        }

        @Override
        String text() {
            String shown = String.valueOf(list.getEditor().getItem()).strip();
            return shown.equals(ownItem) ? ownText : shown;
        }

        @Override
        void setText(String text) {
            if (ownItem != null) {
                list.removeItem(ownItem);
                ownItem = null;
                ownText = null;
            }
            String name = shippedName(text);
            if (name == null) {
                ownItem = text.substring(0, text.indexOf(':')) + " (this run's)";
                ownText = text;
                list.addItem(ownItem);
                name = ownItem;
            }
            list.setSelectedItem(name);
            list.getEditor().setItem(name);
            // A long name shows from its start, not scrolled to its end.
            if (list.getEditor().getEditorComponent() instanceof javax.swing.text.JTextComponent editor) {
                editor.setCaretPosition(0);
            }
        }

        /** The shipped body {@code text} names or is written out in full, or null for another body. */
        private static String shippedName(String text) {
            if (!BodyFile.isInline(text)) {
                return text;
            }
            String name = text.substring(0, text.indexOf(':'));
            if (!BodyFile.SHIPPED.contains(name)) {
                return null;
            }
            try {
                BodyDefinition body = BodyFile.parseInline(text, "settings");
                return BodyFile.shipped(name).equals(body) ? name : null;
            } catch (InvalidSettingException | IllegalStateException e) {
                // Not this program's shipped body of that name: the run's own.
                return null;
            }
        }

        @Override
        void setEditable(boolean editable) {
            list.setEnabled(editable);
        }

        @Override
        boolean editable() {
            return list.isEnabled();
        }
    }

    /**
     * Names chosen with a check box each. Their order matters (inputs feed the brain's nodes in
     * order), so the order of the text last shown is kept, and a name checked since comes after.
     */
    static final class Choices extends SettingInput {
        /**
         * One column: two of "ground-ahead"'s width no longer fit the settings column at the
         * window's minimum size; the settings scroll, so a taller list costs nothing.
         */
        private final JPanel panel = new JPanel(new java.awt.GridLayout(0, 1, 0, 0));
        private final Map<String, JCheckBox> boxes = new LinkedHashMap<>();
        private final List<String> order = new ArrayList<>();

        Choices(Setting<?> setting, List<String> names) {
            panel.setName(setting.key());
            for (String name : names) {
                JCheckBox box = new JCheckBox(name);
                box.setName(setting.key() + ":" + name);
                box.addActionListener(e -> {
                    order.remove(name);
                    if (box.isSelected()) {
                        order.add(name);
                    }
                });
                boxes.put(name, box);
                panel.add(box);
            }
        }

        @Override
        JComponent component() {
            return panel;
        }

        @Override
        String text() {
            List<String> chosen = new ArrayList<>();
            for (String name : order) {
                if (boxes.get(name).isSelected()) {
                    chosen.add(name);
                }
            }
            return String.join(",", chosen);
        }

        @Override
        void setText(String text) {
            order.clear();
            boxes.values().forEach(box -> box.setSelected(false));
            for (String part : text.split(",")) {
                JCheckBox box = boxes.get(part.strip());
                if (box != null && !order.contains(part.strip())) {
                    box.setSelected(true);
                    order.add(part.strip());
                }
            }
        }

        @Override
        void setEditable(boolean editable) {
            boxes.values().forEach(box -> box.setEnabled(editable));
        }

        @Override
        boolean editable() {
            return boxes.values().iterator().next().isEnabled();
        }

        /** The check box of {@code name}. */
        JCheckBox box(String name) {
            return boxes.get(name);
        }
    }
}
