package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTextField;
import net.geneticreanimation.io.Installation;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.SettingValues;
import net.geneticreanimation.sim.ParallelEvaluator;

/**
 * The run's settings: editable before a run, read-only during it. The fields hold text; a
 * run's config is the window's base settings overridden by the fields and checked by
 * {@link RunConfig#from}, so a bad value is reported as {@code <field> field: problem}, the
 * way the command line reports {@code --option: problem}. The fields are the settings declared
 * {@link Setting#inWindow}, in declaration order, each a control that suits it ({@link
 * SettingInput}: a list for {@code joint}, check boxes for {@code inputs}), labelled with its
 * unit, its help a wrapped tooltip on label and control alike; the others (physics,
 * tournament, elite) come from the base: the built-in defaults, or a {@code --config} file.
 * Confined to the Event Dispatch Thread.
 */
final class SettingsPanel extends JPanel implements FileActions.Fields, javax.swing.Scrollable {
    private final Map<Setting<?>, SettingInput> fields = new LinkedHashMap<>();
    /** Tooltips wrap at this width, in pixels, so no line runs off the screen. */
    static final int TOOLTIP_WIDTH_PX = 320;
    private final JTextField threads = new JTextField(6);
    private final JTextField folder = new JTextField(14);
    private final JButton chooseFolder = new JButton("...");
    private final JLabel origin = new JLabel(" ");
    /** Each field's label, and its help (the tooltip it has while it applies). */
    private final Map<Setting<?>, JLabel> labels = new LinkedHashMap<>();
    private final Map<Setting<?>, String> helps = new LinkedHashMap<>();
    /** The fields that do not apply to the body chosen, with why. */
    private final Map<Setting<?>, String> notApplying = new LinkedHashMap<>();
    private final BodyPreview preview = new BodyPreview();
    private boolean editable = true;
    private RunConfig base;

    SettingsPanel(RunConfig initial, int threadCount, Optional<Path> runFolder) {
        super(new GridBagLayout());
        setBorder(BorderFactory.createTitledBorder("Settings"));
        int row = 0;
        for (Setting<?> setting : Setting.values()) {
            if (!setting.inWindow()) {
                continue;
            }
            SettingInput field = SettingInput.of(setting);
            String help = wrapped(field instanceof SettingInput.Choices ? setting.help() + " Tick each one to feed:"
                    + " they feed the nodes in the order shown by the run, a sense ticked since comes last. On the"
                    + " command line: --" + setting.key() + ", a comma-separated list."
                    : setting.help() + " Allowed: " + setting.type().range() + ". On the command line: --"
                    + setting.key() + ".");
            field.component().setToolTipText(help);
            fields.put(setting, field);
            helps.put(setting, help);
            java.awt.Component control = field.component();
            if (field instanceof SettingInput.BodyChoice body) {
                control = withBrowse(body);
                body.onChange(this::applyBody);
            }
            JLabel name = addRow(row++, label(setting), control);
            name.setToolTipText(help);
            labels.put(setting, name);
            if (setting == Setting.BODY) {
                GridBagConstraints c = constraints(1, row++);
                c.fill = GridBagConstraints.HORIZONTAL;
                add(preview, c);
            }
        }
        threads.setName("threads");
        String threadsHelp = wrapped("Evaluation threads; any number gives the same results, bit for bit (all cores"
                + " by default). On the command line: --threads.");
        threads.setToolTipText(threadsHelp);
        addRow(row++, "threads", threads).setToolTipText(threadsHelp);
        folder.setToolTipText(wrapped("Run folder to write; empty: a new folder under " + Installation.current().runs()));
        folder.setName("run folder");
        chooseFolder.setToolTipText("Choose the run folder");
        chooseFolder.addActionListener(e -> chooseFolder());
        JPanel folderRow = new JPanel(new BorderLayout(2, 0));
        folderRow.add(folder, BorderLayout.CENTER);
        folderRow.add(chooseFolder, BorderLayout.EAST);
        addRow(row++, "run folder", folderRow);
        GridBagConstraints c = constraints(0, row);
        c.gridwidth = 2;
        add(origin, c);
        origin.setName("settings origin");
        show(initial, threadCount);
        runFolder.ifPresent(p -> folder.setText(p.toString()));
    }

    /**
     * The label of {@code setting}'s control, as its declaration gives it (its name in words, with
     * its unit where it has one); the population's names what the body is made of.
     */
    static String label(Setting<?> setting) {
        return setting == Setting.POPULATION ? BodyRules.populationLabel(net.geneticreanimation.creature.BodyDefinition.WORM)
                : setting.label();
    }

    /** {@code text} as a tooltip that wraps at {@link #TOOLTIP_WIDTH_PX}. */
    static String wrapped(String text) {
        String escaped = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
        return "<html><body style='width: " + TOOLTIP_WIDTH_PX + "px'>" + escaped + "</body></html>";
    }

    private JLabel addRow(int row, String label, Component field) {
        JLabel name = new JLabel(label);
        add(name, constraints(0, row));
        GridBagConstraints c = constraints(1, row);
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        add(field, c);
        return name;
    }

    private static GridBagConstraints constraints(int x, int y) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridx = x;
        c.gridy = y;
        c.anchor = GridBagConstraints.WEST;
        c.insets = new Insets(2, 4, 2, 4);
        return c;
    }

    /** Shows {@code config}'s values, which become the base of the next run. */
    void show(RunConfig config, int threadCount) {
        base = config;
        Map<Setting<?>, String> values = config.toValues();
        fields.forEach((setting, field) -> field.setText(values.get(setting)));
        threads.setText(Integer.toString(threadCount));
        java.util.List<String> carried = BodyRules.carriedUnseen(config);
        origin.setText(carried.isEmpty() ? " " : "<html><body style='width: 300px'>Also carried into the next run"
                + " (no field here): " + String.join(", ", carried) + "</body></html>");
        applyBody();
    }

    /** The text of the note under the fields: settings carried unseen, or a starting file's population. */
    String originNote() {
        return origin.getText();
    }

    /** A body field with a button beside it to choose a body file. */
    private JPanel withBrowse(SettingInput.BodyChoice body) {
        JButton browse = new JButton("...");
        browse.setName("choose body");
        browse.setToolTipText("Choose a body file (docs/bodies.md)");
        browse.addActionListener(e -> {
            JFileChooser chooser = new JFileChooser(Installation.current().examples()
                    .orElse(Path.of("")).toAbsolutePath().toFile());
            chooser.setDialogTitle("Choose a body file");
            chooser.setFileFilter(new javax.swing.filechooser.FileNameExtensionFilter("Body files (*.body)", "body"));
            if (chooser.showOpenDialog(this) == JFileChooser.APPROVE_OPTION) {
                body.setText(chooser.getSelectedFile().toPath().toString());
                applyBody();
            }
        });
        bodyBrowse = browse;
        JPanel row = new JPanel(new BorderLayout(2, 0));
        row.add(body.component(), BorderLayout.CENTER);
        row.add(browse, BorderLayout.EAST);
        return row;
    }

    private JButton bodyBrowse;

    /**
     * The body chosen now, or null if the body field names none that can be read: the fields
     * that do not apply to it are disabled and say why, the population is labelled with its
     * plural and the preview draws it.
     */
    net.geneticreanimation.creature.BodyDefinition applyBody() {
        SettingInput body = fields.get(Setting.BODY);
        net.geneticreanimation.creature.BodyDefinition chosen;
        try {
            chosen = Setting.BODY.type().parse(Setting.BODY.key(), body.text(), "body field");
        } catch (InvalidSettingException | RuntimeException e) {
            preview.show(null, body.text());
            return null;
        }
        preview.show(chosen, body.text());
        labels.get(Setting.POPULATION).setText(BodyRules.populationLabel(chosen));
        notApplying.clear();
        fields.forEach((setting, field) -> {
            java.util.Optional<String> why = BodyRules.whyNot(setting, chosen);
            why.ifPresent(reason -> notApplying.put(setting, reason));
            String tip = why.map(reason -> wrapped("Does not apply: " + reason + ".")).orElse(helps.get(setting));
            field.component().setToolTipText(tip);
            labels.get(setting).setToolTipText(tip);
            labels.get(setting).setEnabled(why.isEmpty());
            if (field instanceof SettingInput.Choice choice && setting == Setting.JOINT) {
                choice.showInstead(why.isPresent() ? BodyRules.ownDrivesShown(chosen) : null);
            }
            field.setEditable(editable && why.isEmpty());
        });
        return chosen;
    }

    /** Why {@code setting}'s field does not apply to the body chosen, or null if it does. */
    String whyNotApplying(Setting<?> setting) {
        return notApplying.get(setting);
    }

    /** Shows a population size that a starting population file dictates, and locks it. */
    void fixPopulation(int size) {
        SettingInput field = fields.get(Setting.POPULATION);
        field.setText(Integer.toString(size));
        field.setEditable(false);
        origin.setText("population: from the starting file");
    }

    /** Forgets a starting file's population size. */
    void releasePopulation(boolean editable) {
        fields.get(Setting.POPULATION).setEditable(editable);
        origin.setText(" ");
    }

    void setEditable(boolean editable) {
        this.editable = editable;
        fields.forEach((setting, field) -> field.setEditable(editable && !notApplying.containsKey(setting)));
        if (bodyBrowse != null) {
            bodyBrowse.setEnabled(editable);
        }
        threads.setEditable(editable);
        folder.setEditable(editable);
        chooseFolder.setEnabled(editable);
    }

    /** The config the fields describe. */
    @Override
    public RunConfig config() throws InvalidSettingException {
        applyBody();
        SettingValues values = base.toSettingValues("settings");
        for (Map.Entry<Setting<?>, SettingInput> e : fields.entrySet()) {
            if (!notApplying.containsKey(e.getKey())) {
                // One that does not apply keeps the base's value, which changes nothing for this body.
                values = values.with(e.getKey(), e.getValue().text(), e.getKey().key() + " field");
            }
        }
        if (base.physics().habitat().terrain().isFlat()) {
            // The window has no terrain field, so its flat ground is never one chosen: a task's own
            // ground applies (climb: steps-up), as on the command line when no terrain is given.
            values = values.with(Setting.TERRAIN, values.get(Setting.TERRAIN).text(),
                    net.geneticreanimation.io.SettingsFile.DEFAULTS_FILE.toString());
        }
        try {
            return RunConfig.from(values);
        } catch (InvalidSettingException e) {
            throw inFieldWords(e);
        }
    }

    /**
     * {@code e} worded for the window: the field named once ("population field: must be in
     * 2..100000, was 1"), and a body file's problem under the body field.
     */
    static InvalidSettingException inFieldWords(InvalidSettingException e) {
        String origin = e.origin();
        String problem = e.getMessage().substring(Math.min(e.getMessage().length(), origin.length() + 2));
        if (origin.endsWith(" field")) {
            String key = origin.substring(0, origin.length() - " field".length());
            String own = problem.startsWith(key + " ") ? problem.substring(key.length() + 1) : problem;
            // The inputs are check boxes here, not a list typed in.
            if (key.equals(Setting.INPUTS.key()) && own.startsWith("must name at least one of ")) {
                own = "tick at least one of " + own.substring("must name at least one of ".length())
                        .replaceAll(",? was empty$", "");
            }
            return new InvalidSettingException(origin, own);
        }
        return new InvalidSettingException(Setting.BODY.key() + " field", e.getMessage());
    }

    @Override
    public int threads() throws InvalidSettingException {
        String text = threads.getText().strip();
        int value;
        try {
            value = Integer.parseInt(text);
        } catch (NumberFormatException e) {
            value = 0;
        }
        if (value < 1 || value > ParallelEvaluator.MAX_THREADS) {
            String shown = text.length() > 20 ? text.substring(0, 20) + "..." : text;
            throw new InvalidSettingException("threads field", "must be a whole number in 1.."
                    + ParallelEvaluator.MAX_THREADS + ", was '" + shown + "'");
        }
        return value;
    }

    /** The control of {@code setting}. */
    SettingInput input(Setting<?> setting) {
        return fields.get(setting);
    }

    /** The run folder typed or chosen, if any. */
    Optional<Path> runFolder() {
        String text = folder.getText().strip();
        return text.isEmpty() ? Optional.empty() : Optional.of(Path.of(text));
    }

    /** Shows the folder a resumed run writes. */
    void showRunFolder(Path directory) {
        folder.setText(directory.toString());
    }

    /** Clears the run folder, so the next run gets a new one. */
    void clearRunFolder() {
        folder.setText("");
    }

    private void chooseFolder() {
        JFileChooser chooser = new JFileChooser(Path.of("").toAbsolutePath().toFile());
        chooser.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        chooser.setDialogTitle("Run folder (new or empty)");
        if (chooser.showSaveDialog(this) == JFileChooser.APPROVE_OPTION) {
            folder.setText(chooser.getSelectedFile().toPath().toString());
        }
    }

    // ---- in a scroll pane: as wide as it is shown, scrolled up and down --------------------

    @Override
    public java.awt.Dimension getPreferredScrollableViewportSize() {
        return getPreferredSize();
    }

    @Override
    public int getScrollableUnitIncrement(java.awt.Rectangle visible, int orientation, int direction) {
        return 16;
    }

    @Override
    public int getScrollableBlockIncrement(java.awt.Rectangle visible, int orientation, int direction) {
        return Math.max(16, visible.height - 16);
    }

    @Override
    public boolean getScrollableTracksViewportWidth() {
        return true;
    }

    @Override
    public boolean getScrollableTracksViewportHeight() {
        return false;
    }
}
