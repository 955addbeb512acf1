package net.geneticreanimation.gui.editor.window;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics2D;
import java.awt.Point;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import javax.imageio.ImageIO;
import javax.swing.Action;
import javax.swing.BorderFactory;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JMenuBar;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.BodyDefinition.Problem;
import net.geneticreanimation.gui.editor.BodyDraft;
import net.geneticreanimation.gui.editor.BodyEditor;
import net.geneticreanimation.gui.editor.BodyRun;
import net.geneticreanimation.gui.editor.BodyText;
import net.geneticreanimation.gui.editor.Selection;
import net.geneticreanimation.gui.editor.TryOut;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.RunConfig;

/**
 * The body editor's window (Body > New body, Body > Edit body, {@code gui --edit FILE}): the
 * {@link BodyCanvas}, the {@link Inspector}'s fields, the problem line and the menus, every
 * action in a menu with its key. Saving, trying and evolving wait for a body without problems.
 * A try-out runs on a thread of its own and plays its drop back when done. Confined to the
 * Event Dispatch Thread.
 */
public final class EditorWindow extends JFrame {
    /** What the editor needs of the window that opened it. */
    public interface Host {
        /** The settings a body is tried and evolved with: the window's fields. */
        RunConfig settings() throws InvalidSettingException;

        /** Starts a run of {@code config} in the window. */
        void evolve(RunConfig config);
    }

    private final BodyEditor editor;
    private final Host host;
    private final BodyCanvas canvas;
    private final JLabel problem = new JLabel(" ");
    private final JLabel status = new JLabel(" ");
    private final EditorActions actions = new EditorActions();
    private final EditCommands commands;
    private final Action save;
    private final Action tryIt;
    private final Action evolve;
    private final Action undo;
    private final Action redo;
    private final TryOutPlayer tries;
    private boolean scripted;

    /** An editor of {@code draft}, from {@code file} (empty for a new body). */
    public EditorWindow(BodyDraft draft, Optional<Path> file, Host host) {
        super("Body editor");
        this.editor = new BodyEditor(draft, file);
        this.host = host;
        this.canvas = new BodyCanvas(editor);
        canvas.onHint(this::hint);
        commands = new EditCommands(editor, canvas, this::hint);
        tries = new TryOutPlayer(editor, canvas, this::hint);
        save = actions.action("Save", key(KeyEvent.VK_S, InputEvent.CTRL_DOWN_MASK), e -> save(false));
        tryIt = actions.action("Try it", key(KeyEvent.VK_F9, 0), e -> tryIt());
        tryIt.putValue(Action.SHORT_DESCRIPTION, "Drop the body under gravity, its drives holding their rest angles,"
                + " for " + (int) TryOut.SECONDS + " s (F9)");
        evolve = actions.action("Evolve this body", key(KeyEvent.VK_F5, 0), e -> evolve());
        evolve.putValue(Action.SHORT_DESCRIPTION, "Start a run with this body and the window's settings (F5)");
        undo = actions.action("Undo", key(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK), e -> editor.undo());
        redo = actions.action("Redo", key(KeyEvent.VK_Y, InputEvent.CTRL_DOWN_MASK), e -> editor.redo());
        setJMenuBar(menus());
        commands.bindNudges();
        add(toolBar(), BorderLayout.NORTH);
        add(canvas, BorderLayout.CENTER);
        Inspector inspector = new Inspector(editor);
        inspector.setPreferredSize(new Dimension(250, 300));
        add(inspector, BorderLayout.EAST);
        JPanel south = new JPanel(new BorderLayout());
        problem.setName("problem");
        problem.setBorder(BorderFactory.createEmptyBorder(3, 6, 0, 6));
        status.setName("status");
        status.setBorder(BorderFactory.createEmptyBorder(2, 6, 3, 6));
        south.add(problem, BorderLayout.NORTH);
        south.add(status, BorderLayout.SOUTH);
        add(south, BorderLayout.SOUTH);
        editor.addListener(this::changed);
        setDefaultCloseOperation(DO_NOTHING_ON_CLOSE);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                close();
            }

            @Override
            public void windowClosed(WindowEvent e) {
                tries.dispose();
            }
        });
        setSize(1100, 680);
        setLocationByPlatform(true);
        changed();
        canvas.setTool(BodyCanvas.Tool.SELECT);
    }

    /** Shows the window with the body fitted into the view. */
    public void open() {
        setVisible(true);
        validate();
        canvas.fit();
        canvas.requestFocusInWindow();
    }

    /** Scripted: no dialogs; problems are shown on the status line only. */
    public void setScripted(boolean on) {
        scripted = on;
    }

    public BodyEditor editor() {
        return editor;
    }

    JComponent canvas() {
        return canvas;
    }

    BodyCanvas bodyCanvas() {
        return canvas;
    }

    /** The latest try-out's result, or null. */
    public TryOut.Result lastTry() {
        return tries.last();
    }

    /** The screen point where arena point (x, y) is drawn now: for driving the pointer from tests and scripts. */
    public Point pointOnScreen(double x, double y) {
        Point2D.Double at = canvas.toScreen(x, y);
        Point origin = canvas.getLocationOnScreen();
        return new Point(origin.x + (int) Math.round(at.x), origin.y + (int) Math.round(at.y));
    }

    /** The canvas as it is drawn now. */
    public BufferedImage canvasPicture() {
        BufferedImage image = new BufferedImage(canvas.getWidth(), canvas.getHeight(), BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        canvas.paint(g);
        g.dispose();
        return image;
    }

    /** The colour the part or joint at fault is outlined in. */
    public static final Color FAULT = BodyCanvas.FAULT;
    /** The colours parts are filled with: the tracked one, and the others. */
    public static final Color TRACKED_FILL = BodyCanvas.TRACKED;
    public static final Color PART_FILL = BodyCanvas.PART;

    /** Whether Save (and so Try it and Evolve this body) can be chosen now. */
    public boolean canSave() {
        return save.isEnabled();
    }

    public String problemText() {
        return problem.getText();
    }

    public String statusText() {
        return status.getText();
    }

    // ---- menus ----------------------------------------------------------------------------------

    private JMenuBar menus() {
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        int shift = InputEvent.SHIFT_DOWN_MASK;
        List<Action> file = Arrays.asList(
                actions.action("New body", key(KeyEvent.VK_N, ctrl), e -> openAnother(BodyDraft.empty("body"), Optional.empty())),
                actions.action("Open body...", key(KeyEvent.VK_O, ctrl), e -> chooseAndOpen()),
                save,
                actions.action("Save as...", key(KeyEvent.VK_S, ctrl | shift), e -> save(true)),
                null,
                actions.action("Close", key(KeyEvent.VK_W, ctrl), e -> close()));
        List<Action> edit = Arrays.asList(undo, redo,
                null,
                actions.unlessTyping("Delete", key(KeyEvent.VK_DELETE, 0), e -> editor.edit(d -> d.delete(editor.selection()),
                        before -> Selection.NONE)),
                actions.action("Duplicate", key(KeyEvent.VK_D, ctrl), e -> commands.duplicate()),
                actions.action("Mirror to the other side", key(KeyEvent.VK_M, ctrl), e -> commands.mirror()),
                actions.unlessTyping("Mark tracked", key(KeyEvent.VK_T, 0), e -> commands.track()),
                null,
                actions.unlessTyping("Select all", key(KeyEvent.VK_A, ctrl), e -> editor.selectAll()),
                actions.action("Select what is at fault", key(KeyEvent.VK_F8, 0), e -> commands.selectFault()),
                actions.action("Select none", key(KeyEvent.VK_ESCAPE, 0), e -> {
                    editor.select(Selection.NONE);
                    canvas.setTool(BodyCanvas.Tool.SELECT);
                }));
        List<Action> add = Arrays.asList(
                actions.unlessTyping("Select tool", key(KeyEvent.VK_V, 0), e -> canvas.setTool(BodyCanvas.Tool.SELECT)),
                actions.unlessTyping("Add part (drag a box)", key(KeyEvent.VK_P, 0), e -> canvas.setTool(BodyCanvas.Tool.PART)),
                actions.unlessTyping("Add joint between the two selected parts", key(KeyEvent.VK_J, 0), e -> commands.addJoint()));
        List<Action> view = Arrays.asList(
                actions.action("Zoom in", key(KeyEvent.VK_EQUALS, ctrl), e -> canvas.zoomBy(1.25)),
                actions.action("Zoom out", key(KeyEvent.VK_MINUS, ctrl), e -> canvas.zoomBy(1 / 1.25)),
                actions.action("Fit the body", key(KeyEvent.VK_0, ctrl), e -> canvas.fit()),
                actions.unlessTyping("Pan left", key(KeyEvent.VK_LEFT, ctrl), e -> canvas.panBy(40, 0)),
                actions.unlessTyping("Pan right", key(KeyEvent.VK_RIGHT, ctrl), e -> canvas.panBy(-40, 0)),
                actions.unlessTyping("Pan up", key(KeyEvent.VK_UP, ctrl), e -> canvas.panBy(0, 40)),
                actions.unlessTyping("Pan down", key(KeyEvent.VK_DOWN, ctrl), e -> canvas.panBy(0, -40)),
                null,
                actions.unlessTyping("Snap to the grid", key(KeyEvent.VK_G, 0), e -> {
                    canvas.setSnapping(!canvas.snapping());
                    hint("Snapping to the grid " + (canvas.snapping() ? "on (" + canvas.gridStep() + " px)" : "off (1 px)"));
                }),
                actions.unlessTyping("Finer grid", key(KeyEvent.VK_OPEN_BRACKET, 0), e -> commands.gridStep(-1)),
                actions.unlessTyping("Coarser grid", key(KeyEvent.VK_CLOSE_BRACKET, 0), e -> commands.gridStep(1)));
        List<Action> body = Arrays.asList(tryIt, evolve);
        JMenuBar bar = new JMenuBar();
        bar.add(EditorActions.menu("File", KeyEvent.VK_F, file));
        bar.add(EditorActions.menu("Edit", KeyEvent.VK_E, edit));
        bar.add(EditorActions.menu("Add", KeyEvent.VK_A, add));
        bar.add(EditorActions.menu("View", KeyEvent.VK_V, view));
        bar.add(EditorActions.menu("Body", KeyEvent.VK_B, body));
        return bar;
    }

    private JToolBar toolBar() {
        return actions.toolBar(Arrays.asList(undo, redo, null, actions.named("Select tool"),
                actions.named("Add part (drag a box)"), actions.named("Add joint between the two selected parts"), null,
                actions.named("Mirror to the other side"), null, save, tryIt, evolve));
    }

    private static KeyStroke key(int code, int modifiers) {
        return KeyStroke.getKeyStroke(code, modifiers);
    }

    private void changed() {
        BodyDraft draft = editor.draft();
        Optional<Problem> found = draft.problem();
        if (found.isPresent()) {
            problem.setForeground(new Color(0xB00000));
            problem.setText(EditCommands.where(draft, found.get()) + found.get().message());
        } else {
            BodyDefinition body = draft.body().orElseThrow();
            problem.setForeground(new Color(0x1E6B2E));
            problem.setText(String.format(Locale.ROOT, "A body: %d parts, %d joints, %.2f worm segments of mass; tracked: %s",
                    body.partCount(), body.jointCount(), body.mass(), body.part(body.tracked()).name()));
        }
        boolean valid = found.isEmpty();
        save.setEnabled(valid);
        tryIt.setEnabled(valid);
        evolve.setEnabled(valid);
        undo.setEnabled(editor.canUndo());
        redo.setEnabled(editor.canRedo());
        setTitle("Body editor: " + draft.name() + editor.file().map(f -> " (" + f + ")").orElse(" (not saved)")
                + (editor.unsaved() ? " *" : ""));
    }

    private void hint(String text) {
        status.setText(text);
    }

    private void report(String title, String message) {
        hint(message);
        if (!scripted) {
            JOptionPane.showMessageDialog(this, message, title, JOptionPane.WARNING_MESSAGE);
        }
    }

    // ---- files ---------------------------------------------------------------------------------

    /** Saves to the body's file (or, with {@code choose} or none yet, one chosen); true if saved. */
    public boolean save(boolean choose) {
        if (editor.draft().problem().isPresent()) {
            report("Cannot save", "Cannot save: " + problem.getText());
            return false;
        }
        Optional<Path> target = choose || editor.file().isEmpty() ? BodyChooser.toSave(this, editor.file())
                : editor.file();
        if (target.isEmpty()) {
            return false;
        }
        return saveTo(target.get());
    }

    /** Saves to {@code target}, atomically; true if saved. */
    public boolean saveTo(Path target) {
        try {
            BodyDraft written = BodyText.save(editor.draft(), target);
            editor.saved(target, written);
            hint("Saved " + target);
            return true;
        } catch (IOException e) {
            report("Cannot save", "Cannot save " + target + ": " + e.getMessage());
        } catch (InputFileException e) {
            report("Cannot save", "Saved, but it does not read back: " + e.getMessage());
        }
        return false;
    }

    private void chooseAndOpen() {
        Optional<Path> file = BodyChooser.toOpen(this, "Open body");
        if (file.isPresent()) {
            try {
                openAnother(BodyText.open(file.get()), file);
            } catch (InputFileException e) {
                report("Cannot open the body", e.getMessage());
            }
        }
    }

    private void openAnother(BodyDraft draft, Optional<Path> file) {
        EditorWindow other = new EditorWindow(draft, file, host);
        other.open();
    }

    /** Closes the window, asking first if there are unsaved edits (unless scripted). */
    public void close() {
        if (editor.unsaved() && !scripted && JOptionPane.showConfirmDialog(this, "The body has edits not saved."
                + " Close it and lose them?", "Close the body?", JOptionPane.OK_CANCEL_OPTION) != JOptionPane.OK_OPTION) {
            return;
        }
        dispose();
    }

    // ---- trying and evolving -------------------------------------------------------------------

    private Optional<RunConfig> runConfig(String title) {
        Optional<BodyDefinition> body = editor.draft().body();
        if (body.isEmpty()) {
            report(title, title + ": " + problem.getText());
            return Optional.empty();
        }
        try {
            return Optional.of(BodyRun.config(host.settings(), body.get()));
        } catch (InvalidSettingException e) {
            report(title, e.getMessage());
            return Optional.empty();
        }
    }

    private void tryIt() {
        runConfig("Cannot try the body").ifPresent(tries::start);
    }

    private void evolve() {
        Optional<RunConfig> config = runConfig("Cannot evolve the body");
        if (config.isPresent()) {
            host.evolve(config.get());
            hint("Evolving " + editor.draft().name() + " in the main window");
        }
    }

    // ---- scripting -----------------------------------------------------------------------------

    /** Saves a PNG picture of the window to {@code file}, atomically, refusing to overwrite the body's file. */
    public void saveScreenshot(Path file) throws IOException {
        validate();
        BufferedImage image = new BufferedImage(getRootPane().getWidth(), getRootPane().getHeight(),
                BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        getRootPane().paint(g);
        g.dispose();
        ByteArrayOutputStream png = new ByteArrayOutputStream();
        ImageIO.write(image, "png", png);
        OutputFiles.write("--screenshot", file, editor.file().map(List::of).orElse(List.of()), png.toByteArray());
    }
}
