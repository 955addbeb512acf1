package net.geneticreanimation.gui.editor.window;

import java.awt.CardLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.Toolkit;
import java.awt.event.FocusAdapter;
import java.awt.event.FocusEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.BiFunction;
import java.util.function.Consumer;
import java.util.function.Function;
import java.util.function.Supplier;
import javax.swing.BorderFactory;
import javax.swing.JCheckBox;
import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTextField;
import net.geneticreanimation.creature.BodyDefinition.AngleLimits;
import net.geneticreanimation.creature.BodyDefinition.Joint;
import net.geneticreanimation.creature.BodyDefinition.Part;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.gui.editor.BodyDraft;
import net.geneticreanimation.gui.editor.BodyEditor;
import net.geneticreanimation.gui.editor.Selection;
import net.geneticreanimation.io.Numbers;

/**
 * The exact values of the one part or joint selected, in fields: Enter (or leaving a field)
 * makes the value typed one edit; a value that is no number is refused with a beep and the
 * field shows the draft's again. Confined to the Event Dispatch Thread.
 */
final class Inspector extends JPanel {
    /** The drive list's entry for a joint that takes the run's {@code joint} setting. */
    static final String RUNS_JOINT = "the run's joint";

    private final BodyEditor editor;
    private final CardLayout cards = new CardLayout();
    private final JLabel nothing = new JLabel();
    private final List<Runnable> partRefreshers = new ArrayList<>();
    private final List<Runnable> jointRefreshers = new ArrayList<>();
    /** The list the fields being made fill themselves from: the part's or the joint's. */
    private List<Runnable> refreshers;
    private final JCheckBox tracked = new JCheckBox("tracked (its travel is the fitness)");
    private final JComboBox<String> drive = new JComboBox<>();
    private final JCheckBox limited = new JCheckBox("limits (rad)");
    private final JLabel joins = new JLabel();
    private boolean refreshing;

    Inspector(BodyEditor editor) {
        this.editor = editor;
        setLayout(cards);
        setBorder(BorderFactory.createTitledBorder("Selected"));
        nothing.setVerticalAlignment(JLabel.TOP);
        add(nothing, "nothing");
        add(partFields(), "part");
        add(jointFields(), "joint");
        editor.addListener(this::refresh);
        refresh();
    }

    private JPanel partFields() {
        JPanel panel = new JPanel(new GridBagLayout());
        refreshers = partRefreshers;
        int row = 0;
        row = text(panel, row, "name", "part name", Part::name, (d, text) -> d.renamePart(part(), text));
        row = number(panel, row, "width (px)", "part width", Part::widthPx,
                (d, v) -> d.resizePart(part(), v, d.parts().get(part()).heightPx()));
        row = number(panel, row, "height (px)", "part height", Part::heightPx,
                (d, v) -> d.resizePart(part(), d.parts().get(part()).widthPx(), v));
        row = number(panel, row, "x (px)", "part x", Part::xPx,
                (d, v) -> d.placePart(part(), v, d.parts().get(part()).yPx()));
        row = number(panel, row, "y (px, down)", "part y", Part::yPx,
                (d, v) -> d.placePart(part(), d.parts().get(part()).xPx(), v));
        row = number(panel, row, "angle (rad)", "part angle", Part::angle, (d, v) -> d.rotatePart(part(), v));
        row = number(panel, row, "density", "part density", Part::density, (d, v) -> d.densityOf(part(), v));
        tracked.setName("tracked");
        tracked.addActionListener(e -> {
            if (!refreshing) {
                editor.edit(d -> d.track(part()));
                refresh();
            }
        });
        panel.add(tracked, at(0, row++, 2));
        panel.add(new JLabel(), filler(row));
        return panel;
    }

    private JPanel jointFields() {
        JPanel panel = new JPanel(new GridBagLayout());
        refreshers = jointRefreshers;
        int row = 0;
        row = jointText(panel, row, "name", "joint name", Joint::name, (d, text) -> d.renameJoint(joint(), text));
        panel.add(joins, at(0, row++, 2));
        row = jointNumber(panel, row, "x (px)", "joint x", Joint::xPx,
                (d, v) -> d.placeJoint(joint(), v, d.joints().get(joint()).yPx()));
        row = jointNumber(panel, row, "y (px, down)", "joint y", Joint::yPx,
                (d, v) -> d.placeJoint(joint(), d.joints().get(joint()).xPx(), v));
        drive.setName("drive");
        drive.addItem(RUNS_JOINT);
        for (JointKind kind : JointKind.values()) {
            drive.addItem(kind.key());
        }
        drive.addActionListener(e -> {
            if (!refreshing) {
                int chosen = drive.getSelectedIndex();
                Optional<JointKind> kind = chosen <= 0 ? Optional.empty() : Optional.of(JointKind.values()[chosen - 1]);
                editor.edit(d -> d.drive(joint(), kind));
            }
        });
        panel.add(new JLabel("drive"), at(0, row, 1));
        panel.add(drive, field(row++));
        limited.setName("limits");
        limited.addActionListener(e -> {
            if (!refreshing) {
                editor.edit(d -> d.limits(joint(), limited.isSelected()
                        ? Optional.of(new AngleLimits(-1, 1)) : Optional.empty()));
            }
        });
        panel.add(limited, at(0, row++, 2));
        row = jointNumber(panel, row, "lower", "lower limit",
                k -> k.limits().map(AngleLimits::lower).orElse(Double.NaN),
                (d, v) -> d.limits(joint(), Optional.of(new AngleLimits(v, limitsOf(d).upper()))));
        row = jointNumber(panel, row, "upper", "upper limit",
                k -> k.limits().map(AngleLimits::upper).orElse(Double.NaN),
                (d, v) -> d.limits(joint(), Optional.of(new AngleLimits(limitsOf(d).lower(), v))));
        panel.add(new JLabel(), filler(row));
        return panel;
    }

    private AngleLimits limitsOf(BodyDraft d) {
        return d.joints().get(joint()).limits().orElse(new AngleLimits(-1, 1));
    }

    private int part() {
        return editor.selection().parts().get(0);
    }

    private int joint() {
        return editor.selection().joints().get(0);
    }

    private int text(JPanel panel, int row, String label, String name, Function<Part, String> value,
                     BiFunction<BodyDraft, String, BodyDraft> change) {
        return field(panel, row, label, name, () -> value.apply(editor.draft().parts().get(part())),
                text -> editor.edit(d -> change.apply(d, text)));
    }

    private int number(JPanel panel, int row, String label, String name, Function<Part, Double> value,
                       BiFunction<BodyDraft, Double, BodyDraft> change) {
        return field(panel, row, label, name, () -> shown(value.apply(editor.draft().parts().get(part()))),
                text -> numberTyped(text, change));
    }

    private int jointText(JPanel panel, int row, String label, String name, Function<Joint, String> value,
                          BiFunction<BodyDraft, String, BodyDraft> change) {
        return field(panel, row, label, name, () -> value.apply(editor.draft().joints().get(joint())),
                text -> editor.edit(d -> change.apply(d, text)));
    }

    private int jointNumber(JPanel panel, int row, String label, String name, Function<Joint, Double> value,
                            BiFunction<BodyDraft, Double, BodyDraft> change) {
        return field(panel, row, label, name, () -> shown(value.apply(editor.draft().joints().get(joint()))),
                text -> numberTyped(text, change));
    }

    private void numberTyped(String text, BiFunction<BodyDraft, Double, BodyDraft> change) {
        Double value = Numbers.decimal(text.strip());
        if (value == null) {
            Toolkit.getDefaultToolkit().beep();
            refresh();
            return;
        }
        editor.edit(d -> change.apply(d, value));
    }

    private static String shown(double value) {
        if (Double.isNaN(value)) {
            return "";
        }
        return value == Math.rint(value) && Math.abs(value) < 1e15 ? Long.toString((long) value) : Double.toString(value);
    }

    private int field(JPanel panel, int row, String label, String name, Supplier<String> value,
                      Consumer<String> typed) {
        JTextField field = new JTextField(9);
        field.setName(name);
        Runnable commit = () -> {
            if (!refreshing && !field.getText().equals(value.get())) {
                typed.accept(field.getText());
            }
        };
        field.addActionListener(e -> commit.run());
        field.addFocusListener(new FocusAdapter() {
            @Override
            public void focusLost(FocusEvent e) {
                if (isShowing() && field.isShowing()) {
                    commit.run();
                }
            }
        });
        refreshers.add(() -> field.setText(value.get()));
        panel.add(new JLabel(label), at(0, row, 1));
        panel.add(field, field(row));
        return row + 1;
    }

    private static GridBagConstraints at(int x, int y, int width) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = x;
        c.gridy = y;
        c.gridwidth = width;
        c.anchor = GridBagConstraints.WEST;
        c.insets = new Insets(2, 4, 2, 4);
        return c;
    }

    private static GridBagConstraints field(int row) {
        GridBagConstraints c = at(1, row, 1);
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        return c;
    }

    private static GridBagConstraints filler(int row) {
        GridBagConstraints c = at(0, row, 2);
        c.weighty = 1;
        return c;
    }

    private void refresh() {
        Selection selection = editor.selection();
        BodyDraft draft = editor.draft();
        refreshing = true;
        try {
            if (selection.parts().size() == 1 && selection.joints().isEmpty()) {
                partRefreshers.forEach(Runnable::run);
                tracked.setSelected(draft.tracked() == part());
                tracked.setEnabled(draft.tracked() != part());
                cards.show(this, "part");
            } else if (selection.joints().size() == 1 && selection.parts().isEmpty()) {
                Joint joint = draft.joints().get(joint());
                jointRefreshers.forEach(Runnable::run);
                joins.setText("joins " + draft.parts().get(joint.partA()).name() + " (A) to "
                        + draft.parts().get(joint.partB()).name() + " (B)");
                drive.setSelectedIndex(joint.drive().map(kind -> kind.ordinal() + 1).orElse(0));
                limited.setSelected(joint.limits().isPresent());
                cards.show(this, "joint");
            } else {
                nothing.setText(selection.isEmpty() ? "<html>Nothing selected.<br>Click a part or a joint.</html>"
                        : "<html>" + selection.parts().size() + " parts and " + selection.joints().size()
                        + " joints selected.</html>");
                cards.show(this, "nothing");
            }
        } finally {
            refreshing = false;
        }
    }
}
