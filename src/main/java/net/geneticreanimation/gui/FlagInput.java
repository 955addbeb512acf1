package net.geneticreanimation.gui;

import javax.swing.JCheckBox;
import javax.swing.JComponent;
import net.geneticreanimation.io.Setting;

/**
 * A yes-or-no setting ({@code evolve-body}) as a check box, read and written as the setting's
 * text, {@code true} or {@code false}. Confined to the Event Dispatch Thread.
 */
final class FlagInput extends SettingInput {
    private final JCheckBox box = new JCheckBox();

    FlagInput(Setting<?> setting) {
        box.setName(setting.key());
    }

    @Override
    JComponent component() {
        return box;
    }

    @Override
    String text() {
        return Boolean.toString(box.isSelected());
    }

    @Override
    void setText(String text) {
        box.setSelected(Boolean.parseBoolean(text.strip()));
    }

    @Override
    void setEditable(boolean editable) {
        box.setEnabled(editable);
    }

    @Override
    boolean editable() {
        return box.isEnabled();
    }
}
