package net.geneticreanimation.gui;

import java.awt.Component;
import java.awt.Container;
import java.awt.Robot;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.AbstractButton;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JList;
import javax.swing.JOptionPane;
import javax.swing.SwingUtilities;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.sim.ReplayFrame;

/**
 * Sessions with the real window, run by {@link WindowInteractionTest} in its own JVM on a
 * (virtual) X display: real key presses through {@link Robot}, real dialogs found among the
 * open windows. Each scenario checks as it goes and throws an {@link AssertionError} naming
 * what was not so. Waits are bounded only against a hung window; every wait is for a state of
 * the window, never for a time.
 */
final class WindowScenarios {
    /** A bound for a hung window, not a measurement. */
    private static final long PATIENCE_MS = 60_000;
    private static MainWindow window;
    private static Robot robot;

    private WindowScenarios() {
    }

    /**
     * The one scenario that needs a program of its own ({@link HiDpiWindowTest}): the scale is
     * chosen before the toolkit starts, once per JVM. Prints {@code PASS} and exits 0, or prints
     * what went wrong and exits 1.
     */
    public static void main(String[] args) {
        try {
            DisplayScale.chooseBeforeTheToolkit();
            double scale = java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getDefaultScreenDevice()
                    .getDefaultConfiguration().getDefaultTransform().getScaleX();
            check(scale == Double.parseDouble(args[0]), "the window scales by " + args[0] + ": " + scale);
            System.out.println("PASS");
            System.out.flush();
            System.exit(0);
        } catch (Throwable e) {
            System.out.println("FAIL: " + e);
            e.printStackTrace(System.out);
            System.out.flush();
            System.exit(1);
        }
    }

    /** Closes every window a scenario left open: the next one starts on an empty screen. */
    static void closeAll() throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            for (Window open : Window.getWindows()) {
                open.dispose();
            }
        });
        window = null;
    }

    private static void openWindow(ViewerRequest request) throws Exception {
        if (robot == null) {
            robot = new Robot();
            robot.setAutoDelay(20);
        }
        SwingUtilities.invokeAndWait(() -> {
            window = new MainWindow(request, problem -> { });
            window.open();
        });
        await("the window is shown", () -> onEdt(() -> window.isShowing()));
    }

    private static ViewerRequest showing(Path run) throws Exception {
        return ViewerRequest.showing(RunHistory.read(run), 1, "test");
    }

    // ---- scenarios ----------------------------------------------------------------------------

    static void openRunAndReplayGeneration(Path run, int generation) throws Exception {
        openWindow(showing(run));
        ViewerModel model = window.model();
        int expected = RunHistory.read(run).config().generations();
        await("every generation listed", () -> onEdt(() -> window.generationList().rows().getModel().getSize() == expected));
        check(onEdt(() -> model.state() == RunState.AT_REST), "the complete run is at rest");
        checkEveryRowShownWhole();
        // Choose the generation in the list, as a click does.
        SwingUtilities.invokeAndWait(() -> window.generationList().rows().setSelectedIndex(generation));
        await("generation " + generation + " replayed", () -> onEdt(() -> model.replayed() != null
                && model.replayed().generation() == generation));
        SwingUtilities.invokeAndWait(() -> model.player().setSpeed(ReplaySpeed.FASTEST));
        await("the replay ends", () -> onEdt(() -> model.player().atEnd()));
        ReplayFrame last = onEdt(() -> window.replayPanel().world().frame());
        check(last.finished(), "the last frame is the end of the life");
        double recorded = onEdt(() -> model.generation(generation).orElseThrow().best().fitness());
        check(Double.compare(last.fitness(), recorded) == 0, "replayed fitness " + last.fitness()
                + " equals the recorded " + recorded);
        check(last.matchesRecord(), "the view says exact match");
    }

    /** The list's rows have one fixed width (so it never measures them all again): the widest row's. */
    private static void checkEveryRowShownWhole() throws Exception {
        JList<Generation> rows = window.generationList().rows();
        int widest = onEdt(() -> {
            int most = 0;
            for (int i = 0; i < rows.getModel().getSize(); i++) {
                most = Math.max(most, rows.getCellRenderer().getListCellRendererComponent(rows,
                        rows.getModel().getElementAt(i), i, false, false).getPreferredSize().width);
            }
            return most;
        });
        int fixed = onEdt(rows::getFixedCellWidth);
        check(widest > 0 && fixed == widest, "the rows are as wide as the widest (" + widest + " px): " + fixed);
        check(onEdt(rows::getFixedCellHeight) > 0, "the rows have a fixed height");
    }

    static void refuseForeignRunFolder(Path folder) throws Exception {
        openWindow(ViewerRequest.starting(RunConfig.defaults(), 1, Optional.empty(), "test"));
        SwingUtilities.invokeAndWait(() -> window.files().readRun(folder, history -> window.model().open(history)));
        JDialog dialog = awaitDialog("Cannot open the run");
        String text = messageOf(dialog);
        check(text.replace('\n', ' ').contains("was not written by this program"), "the dialog says why: " + text);
        close(dialog);
        check(onEdt(() -> window.model().generations().isEmpty() && window.model().runDirectory() == null),
                "nothing is shown");
    }

    static void saveOverAnExistingFileAsks(Path genome, Path existing) throws Exception {
        SavedGenome saved = SavedGenome.load(genome, Optional.empty(), Optional.empty());
        openWindow(ViewerRequest.replaying(saved, 1, "test"));
        byte[] before = Files.readAllBytes(existing);
        SwingUtilities.invokeLater(() -> window.files().menu().get(5).actionPerformed(null));
        JDialog chooserDialog = awaitDialog("Save the replayed genome");
        JFileChooser chooser = find(chooserDialog, JFileChooser.class);
        SwingUtilities.invokeLater(() -> {
            chooser.setSelectedFile(existing.toFile());
            chooser.approveSelection();
        });
        JDialog question = awaitDialog("Replace?");
        String text = messageOf(question);
        check(text.contains(existing.toString()), "the question names the file: " + text);
        press(question, "Cancel");
        await("the question is gone", () -> onEdt(() -> !question.isShowing()));
        check(onEdt(chooserDialog::isShowing), "the chooser stays open to choose again");
        check(java.util.Arrays.equals(before, Files.readAllBytes(existing)), "the file is unchanged");
        SwingUtilities.invokeLater(chooser::approveSelection);
        JDialog again = awaitDialog("Replace?");
        press(again, "Replace");
        await("the chooser is gone", () -> onEdt(() -> !chooserDialog.isShowing()));
        await("the genome is saved", () -> !java.util.Arrays.equals(before, Files.readAllBytes(existing)));
        check(Files.isRegularFile(SavedGenome.ownSettings(existing)), "its settings are saved beside it");
        check(SavedGenome.load(existing, Optional.empty(), Optional.empty()).genome().equals(saved.genome()),
                "the saved genome is the replayed one");
    }

    /** At the window's minimum size, 900 x 600, every button, check box and choice is shown whole. */
    static void everythingIsReachableAtTheMinimumSize(Path run) throws Exception {
        openWindow(showing(run));
        SwingUtilities.invokeAndWait(() -> {
            window.setSize(window.getMinimumSize());
            window.validate();
        });
        await("the window is 900 x 600", () -> onEdt(() -> window.getWidth() == 900 && window.getHeight() == 600));
        SwingUtilities.invokeAndWait(() -> window.model().setShown(View.BRAIN, true));
        List<String> hidden = onEdt(() -> {
            window.validate();
            List<String> problems = new ArrayList<>();
            java.awt.Rectangle visible = new java.awt.Rectangle(0, 0, window.getRootPane().getWidth(),
                    window.getRootPane().getHeight());
            List<javax.swing.JComponent> controls = new ArrayList<>();
            controls.addAll(all(window.getRootPane(), AbstractButton.class));
            controls.addAll(all(window.getRootPane(), javax.swing.JComboBox.class));
            for (javax.swing.JComponent c : controls) {
                if (c.getParent() instanceof javax.swing.JComboBox || c.getParent() instanceof javax.swing.JScrollBar
                        || c instanceof javax.swing.JMenuItem && !(c instanceof javax.swing.JMenu)) {
                    continue; // a combo box's arrow, a scroll bar's, an item of a closed menu
                }
                java.awt.Rectangle bounds = SwingUtilities.convertRectangle(c.getParent(), c.getBounds(),
                        window.getRootPane());
                // The settings scroll at this height: a control there is reachable inside its scroll pane.
                java.awt.Container scroll = SwingUtilities.getAncestorOfClass(javax.swing.JScrollPane.class, c);
                boolean scrolled = scroll != null && "settings scroll".equals(scroll.getName());
                boolean whole = c.isShowing() && (scrolled || visible.contains(bounds))
                        && c.getWidth() >= c.getPreferredSize().width - 1;
                if (!whole) {
                    problems.add(c.getClass().getSimpleName() + " '" + (c instanceof AbstractButton b ? b.getText() : "")
                            + "' at " + bounds);
                }
            }
            return problems;
        });
        check(hidden.isEmpty(), "every control shows whole at 900 x 600, but not " + hidden);
    }

    /** W shows every worm of the replayed generation, B the brain, whose colours step with the replay. */
    static void wholeGenerationAndBrain(Path run) throws Exception {
        openWindow(showing(run));
        ViewerModel model = window.model();
        await("a generation is replayed", () -> onEdt(() -> model.replayed() != null));
        int population = onEdt(() -> model.runConfig().ga().populationSize());
        SwingUtilities.invokeAndWait(() -> window.replayPanel().world().requestFocusInWindow());
        await("the focus is in the world", () -> onEdt(() -> window.replayPanel().world().isFocusOwner()));
        key(KeyEvent.VK_W, 0);
        await("the whole generation is shown", () -> onEdt(() -> model.shows(View.WHOLE_GENERATION)));
        ReplayPlayer player = model.player();
        await("every worm of the generation is replayed", () -> onEdt(() -> player.companions() == population - 1
                && player.companionFrames().size() == population - 1));
        BufferedImage world = onEdt(() -> picture(window.replayPanel().world()));
        check(world.getWidth() > 0, "the world view is drawn");

        key(KeyEvent.VK_B, 0);
        BrainView brain = window.replayPanel().brain();
        await("the brain is shown", () -> onEdt(brain::isShowing));
        SwingUtilities.invokeAndWait(() -> player.setSpeed(ReplaySpeed.QUARTER));
        Set<String> pictures = new HashSet<>();
        Set<Integer> steps = new HashSet<>();
        for (int k = 0; k < 4; k++) {
            int step = onEdt(() -> brain.frame().step());
            await("the replay steps on", () -> onEdt(() -> brain.frame().step() >= step + 40 || player.atEnd()));
            steps.add(onEdt(() -> brain.frame().step()));
            pictures.add(onEdt(() -> nodeColours(brain)));
        }
        check(pictures.size() > 1, "the brain's node colours change as the replay steps: " + pictures + " at " + steps);

        // Pointing at node 1 names its role and rings the joint it drives in the world view.
        java.awt.Point node = nodeOnScreen(brain, model, 1);
        robot.mouseMove(node.x, node.y);
        robot.waitForIdle();
        WorldView view = window.replayPanel().world();
        await("the joint node 1 drives is ringed", () -> onEdt(() -> view.highlightedJoint() == 1));
        String role = onEdt(() -> brain.describe(node.x - brain.getLocationOnScreen().x,
                node.y - brain.getLocationOnScreen().y));
        check(role.startsWith("node 1: input height at joint 2, drives joint 2; value "), "the node's role: " + role);
        java.awt.Point away = onEdt(() -> view.getLocationOnScreen());
        robot.mouseMove(away.x + 20, away.y + 20);
        await("no joint is ringed once the pointer leaves", () -> onEdt(() -> view.highlightedJoint() == -1));
    }

    /**
     * A run of a body other than the worm ({@link net.geneticreanimation.testing.TestBodies#THREE_PARTS}: a torso, a head
     * joined by muscles, a turned tail joined by a servo): the world draws its parts and its
     * tracked part's dot, the settings name its body, and pointing at the brain's node 2 (the
     * hip's servo, after the neck's two muscles) names the hip and rings it, joint 1.
     */
    /** Where brain node {@code k} of the replayed genome is drawn, on the screen. */
    private static java.awt.Point nodeOnScreen(BrainView brain, ViewerModel model, int k) throws Exception {
        return onEdt(() -> {
            int nodes = net.geneticreanimation.brain.Brain.sideOf(
                    model.replayed().config().blueprint().brain().genomeLength());
            java.awt.geom.Point2D.Double c = net.geneticreanimation.render.BrainPainter.nodeCentre(k, nodes,
                    brain.getWidth(), brain.getHeight());
            java.awt.Point origin = brain.getLocationOnScreen();
            return new java.awt.Point(origin.x + (int) c.x, origin.y + (int) c.y);
        });
    }

    static void anyBodyRunIsShown(Path run) throws Exception {
        openWindow(showing(run));
        ViewerModel model = window.model();
        await("a generation is replayed", () -> onEdt(() -> model.replayed() != null));
        // The world shows its first frame a moment after the replay is chosen.
        await("the world shows a frame", () -> onEdt(() -> window.replayPanel().world().frame() != null));
        ReplayFrame frame = onEdt(() -> window.replayPanel().world().frame());
        check(frame != null && frame.body().name().equals("three") && frame.pose().parts() == 3,
                "the world shows the run's body: " + (frame == null ? null : frame.body().name()));
        String body = onEdt(() -> String.valueOf(((javax.swing.JComboBox<?>) find(window, SettingsPanel.class)
                .input(net.geneticreanimation.io.Setting.BODY).component()).getSelectedItem()));
        check(body.equals("three (this run's)"), "the settings name the run's body: " + body);
        BufferedImage world = onEdt(() -> picture(window.replayPanel().world()));
        check(net.geneticreanimation.testing.Pixels.count(world, net.geneticreanimation.render.WorldPainter.WORM_FILL, 3)
                > 100, "the parts are drawn");
        check(net.geneticreanimation.testing.Pixels.count(world, net.geneticreanimation.render.WorldPainter.TRACKED_MARK,
                20) > 3, "the tracked part is dotted");

        SwingUtilities.invokeAndWait(() -> window.replayPanel().world().requestFocusInWindow());
        await("the focus is in the world", () -> onEdt(() -> window.replayPanel().world().isFocusOwner()));
        key(KeyEvent.VK_B, 0);
        BrainView brain = window.replayPanel().brain();
        await("the brain is shown", () -> onEdt(brain::isShowing));
        java.awt.Point node = nodeOnScreen(brain, model, 2);
        robot.mouseMove(node.x, node.y);
        robot.waitForIdle();
        WorldView view = window.replayPanel().world();
        await("the hip, the joint node 2 drives, is ringed", () -> onEdt(() -> view.highlightedJoint() == 1));
        String role = onEdt(() -> brain.describe(node.x - brain.getLocationOnScreen().x,
                node.y - brain.getLocationOnScreen().y));
        check(role.startsWith("node 2: drives joint hip; value "), "the node's role: " + role);
    }

    /** The colour in the middle of each node of the brain view, as it draws itself now. */
    private static String nodeColours(BrainView brain) {
        BufferedImage image = picture(brain);
        int nodes = net.geneticreanimation.brain.Brain.sideOf(window.model().replayed().genome().length());
        StringBuilder colours = new StringBuilder();
        for (int i = 0; i < nodes; i++) {
            java.awt.geom.Point2D.Double c = net.geneticreanimation.render.BrainPainter.nodeCentre(i, nodes,
                    image.getWidth(), image.getHeight());
            colours.append(Integer.toHexString(image.getRGB((int) c.x - 3, (int) c.y + 3) & 0xFFFFFF)).append(' ');
        }
        return colours.toString();
    }

    private static BufferedImage picture(javax.swing.JComponent component) {
        BufferedImage image = new BufferedImage(component.getWidth(), component.getHeight(), BufferedImage.TYPE_INT_RGB);
        java.awt.Graphics2D g = image.createGraphics();
        component.paint(g);
        g.dispose();
        return image;
    }

    /**
     * Each shortcut of docs/gui.md, with the focus in the generation list, the world view and
     * the play button in turn ({@code target}).
     */
    static void shortcutsWorkWhereverTheFocusIs(Path run, String target) throws Exception {
        openWindow(showing(run));
        ViewerModel model = window.model();
        await("a generation is replayed", () -> onEdt(() -> model.replayed() != null));
        Component focus = onEdt(() -> switch (target) {
            case "list" -> window.generationList().rows();
            case "world" -> window.replayPanel().world();
            case "button" -> window.replayPanel().playButton();
            default -> throw new IllegalArgumentException(target);
        });
        SwingUtilities.invokeAndWait(focus::requestFocusInWindow);
        await("the focus is in the " + target, () -> onEdt(focus::isFocusOwner));
        ReplayPlayer player = model.player();

        SwingUtilities.invokeAndWait(() -> player.setSpeed(ReplaySpeed.QUARTER));
        boolean playing = onEdt(player::playing);
        key(KeyEvent.VK_SPACE, 0);
        await("Space plays or pauses", () -> onEdt(() -> player.playing() != playing));
        key(KeyEvent.VK_SPACE, 0);
        await("Space again", () -> onEdt(() -> player.playing() == playing));

        SwingUtilities.invokeAndWait(() -> player.setSpeed(ReplaySpeed.NORMAL));
        key(KeyEvent.VK_EQUALS, 0);
        await("= is faster", () -> onEdt(() -> player.speed() == ReplaySpeed.DOUBLE));
        key(KeyEvent.VK_MINUS, 0);
        await("- is slower", () -> onEdt(() -> player.speed() == ReplaySpeed.NORMAL));

        await("the replay moves on", () -> onEdt(() -> player.step() > 200 || player.atEnd()));
        int before = onEdt(player::step);
        // Heard as it happens: key() waits for the window to be idle, which under load takes
        // long enough for the restarted replay to pass the step it was restarted from again.
        net.geneticreanimation.sim.ReplayTrack replayed = onEdt(player::track);
        java.util.concurrent.atomic.AtomicBoolean restarted = new java.util.concurrent.atomic.AtomicBoolean();
        SwingUtilities.invokeAndWait(() -> player.addStateListener(() -> {
            if (player.track() == replayed && player.step() < before && player.playing()) {
                restarted.set(true);
            }
        }));
        key(KeyEvent.VK_HOME, 0);
        try {
            await("Home restarts the replay", restarted::get);
        } catch (AssertionError e) {
            // Say what the window was doing instead, for a failure seen only now and then.
            throw new AssertionError(e.getMessage() + " (step " + before + " before Home; now step "
                    + onEdt(player::step) + ", playing " + onEdt(player::playing) + ", at end " + onEdt(player::atEnd)
                    + ", focus on " + onEdt(() -> String.valueOf(java.awt.KeyboardFocusManager
                            .getCurrentKeyboardFocusManager().getFocusOwner())).replaceAll("\\[.*", "") + ")", e);
        }

        int shown = onEdt(() -> model.replayed().generation());
        key(KeyEvent.VK_PAGE_UP, 0);
        await("Page Up replays the previous generation", () -> onEdt(() -> model.replayed().generation() == shown - 1));
        key(KeyEvent.VK_PAGE_DOWN, 0);
        await("Page Down replays the next generation", () -> onEdt(() -> model.replayed().generation() == shown));
        check(onEdt(focus::isFocusOwner), "the focus stayed in the " + target);

        int ctrl = InputEvent.CTRL_DOWN_MASK;
        int shift = InputEvent.SHIFT_DOWN_MASK;
        key(KeyEvent.VK_B, 0);
        await("B shows the brain", () -> onEdt(() -> model.shows(View.BRAIN)));
        key(KeyEvent.VK_B, 0);
        await("B hides it", () -> onEdt(() -> !model.shows(View.BRAIN)));
        key(KeyEvent.VK_W, 0);
        await("W shows the whole generation", () -> onEdt(() -> model.shows(View.WHOLE_GENERATION)));
        key(KeyEvent.VK_W, 0);
        await("W hides it", () -> onEdt(() -> !model.shows(View.WHOLE_GENERATION)));
        WorldView world = window.replayPanel().world();
        key(KeyEvent.VK_EQUALS, ctrl);
        await("Ctrl+= zooms in", () -> onEdt(() -> world.zoom() > 1));
        key(KeyEvent.VK_0, ctrl);
        await("Ctrl+0 goes back to the original size", () -> onEdt(() -> world.zoom() == 1));
        key(KeyEvent.VK_MINUS, ctrl);
        await("Ctrl+- zooms out", () -> onEdt(() -> world.zoom() < 1));
        check(onEdt(() -> player.speed() == ReplaySpeed.NORMAL), "zooming leaves the speed alone");
        dialogKey(KeyEvent.VK_O, ctrl, "Open a genome or population file", focus);
        dialogKey(KeyEvent.VK_O, ctrl | shift, "Evolve from a population file", focus);
        dialogKey(KeyEvent.VK_R, ctrl, "Open a run folder", focus);
        dialogKey(KeyEvent.VK_R, ctrl | shift, "Continue a run cut short", focus);
        dialogKey(KeyEvent.VK_S, ctrl, "Save the replayed genome", focus);
        dialogKey(KeyEvent.VK_S, ctrl | shift, "Save the run's best genome so far", focus);
        dialogKey(KeyEvent.VK_E, ctrl, "Export the fitness chart", focus);
        dialogKey(KeyEvent.VK_G, ctrl, "Record the replay as a GIF", focus);

        refocus(focus);
        key(KeyEvent.VK_F5, 0);
        await("F5 starts a run", () -> onEdt(model::evolving));
        key(KeyEvent.VK_F6, 0);
        await("F6 pauses it", () -> onEdt(() -> model.state() == RunState.PAUSED));
        key(KeyEvent.VK_F6, 0);
        await("F6 continues it", () -> onEdt(() -> model.state() == RunState.EVOLVING));
        key(KeyEvent.VK_F5, shift);
        await("Shift+F5 stops it", () -> onEdt(() -> !model.evolving()));

        key(KeyEvent.VK_Q, ctrl);
        await("Ctrl+Q closes the window", () -> onEdt(() -> !window.isDisplayable()));
        window.awaitRunEnd();
    }

    /**
     * After a click on an old generation, F5 and Open run replace the world view's worm (its
     * caption names the run shown), and Open genome replaces the settings, list and chart.
     */
    static void oneRunIsShownAtATime(Path run, Path genome) throws Exception {
        openWindow(showing(run));
        ViewerModel model = window.model();
        await("a generation is replayed", () -> onEdt(() -> model.replayed() != null));
        clickRow(1);
        await("generation 1 replayed", () -> onEdt(() -> model.replayedGeneration() == 1));
        check(onEdt(() -> !model.followsNewest()), "a click turns following off");

        key(KeyEvent.VK_F5, 0);
        await("F5 starts a run", () -> onEdt(model::evolving));
        String newRun = onEdt(() -> model.runIdentity().name());
        check(!newRun.equals(run.getFileName().toString()), "the new run has a folder of its own: " + newRun);
        check(onEdt(() -> worldCaption() == null || worldCaption().startsWith(newRun + ": ")),
                "the world shows nothing of the run before: " + onEdt(WindowScenarios::worldCaption));
        check(onEdt(() -> window.replayPanel().world().hint().equals(WorldView.EVOLVING_HINT)),
                "the empty world says the first generation is being evolved, not to press F5");
        await("the world replays the new run's first generation", () -> onEdt(() -> worldCaption() != null
                && worldCaption().startsWith(newRun + ": generation 0")));
        await("a second generation", () -> onEdt(() -> model.generations().size() >= 2));
        SwingUtilities.invokeLater(() -> window.dispatchEvent(new java.awt.event.WindowEvent(window,
                java.awt.event.WindowEvent.WINDOW_CLOSING)));
        JDialog closing = awaitDialog("Stop the run and close?");
        press(closing, "Cancel");
        await("the question is gone", () -> onEdt(() -> !closing.isShowing()));
        check(onEdt(() -> window.isDisplayable() && model.evolving()), "Cancel keeps the window and the run");
        refocus(window.replayPanel().world());
        key(KeyEvent.VK_F5, InputEvent.SHIFT_DOWN_MASK);
        await("Shift+F5 stops it", () -> onEdt(() -> !model.evolving()));
        check(onEdt(() -> model.status().contains(StatusLine.CONTINUE_ACTION)), "the status says how to continue: "
                + onEdt(model::status));
        key(KeyEvent.VK_R, InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK);
        JDialog question = awaitDialog("Continue this run?");
        check(messageOf(question).contains(onEdt(() -> model.runDirectory().toString())),
                "Continue asks about the run shown, without a folder to choose: " + messageOf(question));
        press(question, "Cancel");
        await("the question is gone", () -> onEdt(() -> !question.isShowing()));
        await("the run is shown again, at rest", () -> onEdt(() -> !model.busy() && model.replayed() != null));
        refocus(window.replayPanel().world());
        // Shown again, the run replays its newest generation: a click on generation 0 chooses an old one.
        clickRow(0);
        await("the new run's generation 0 chosen", () -> onEdt(() -> model.replayedGeneration() == 0
                && !model.followsNewest()));

        refocus(window.replayPanel().world());
        key(KeyEvent.VK_R, InputEvent.CTRL_DOWN_MASK);
        choose(awaitDialog("Open a run folder"), run);
        String opened = run.getFileName().toString();
        int newest = RunHistory.read(run).generations().size() - 1;
        await("Open run replaces the world's worm", () -> onEdt(() -> worldCaption() != null
                && worldCaption().startsWith(opened + ": generation " + newest + ", best")));
        check(onEdt(() -> model.runDirectory().equals(run)), "the opened run is shown");

        SavedGenome saved = SavedGenome.load(genome, Optional.empty(), Optional.empty());
        refocus(window.replayPanel().world());
        key(KeyEvent.VK_O, InputEvent.CTRL_DOWN_MASK);
        choose(awaitDialog("Open a genome or population file"), genome);
        await("Open genome replaces the world's worm", () -> onEdt(() -> worldCaption() != null
                && worldCaption().equals(saved.caption())));
        check(onEdt(() -> window.generationList().rows().getModel().getSize() == 0), "the list is empty");
        check(onEdt(() -> window.chartView().chart().generations() == 0), "the chart is empty");
        RunConfig fields = onEdt(() -> window.settingsPanel().config());
        check(fields.equals(saved.config()), "the settings are the genome's: " + fields + " against " + saved.config());
        check(!saved.config().equals(RunHistory.read(run).config()), "(the genome's settings differ from the run's)");

        // A folder of recordings/ holds a saved genome, not a whole run: Open run replays it.
        RunHistory again = RunHistory.read(run);
        SwingUtilities.invokeAndWait(() -> model.open(again));
        await("the run is shown again", () -> onEdt(() -> !model.generations().isEmpty()));
        SwingUtilities.invokeAndWait(() -> window.files().readRun(genome.getParent(), model::open));
        await("Open run on a recording replays its worm", () -> onEdt(() -> model.generations().isEmpty()
                && saved.caption().equals(worldCaption())));
        check(onEdt(() -> model.status().contains("holds a saved genome, not a whole run")), "the status says why: "
                + onEdt(model::status));
    }

    /**
     * The tools to look closely, with the real mouse and keys: the seek bar dragged, then single
     * steps to step {@code target}, whose frame equals a replay's of its own stopped there; the
     * numpad's + and - change the speed; a drag pans the world view and F follows the worm again.
     */
    static void lookClosely(Path run, int target) throws Exception {
        openWindow(showing(run));
        ViewerModel model = window.model();
        ReplayPlayer player = model.player();
        WorldView world = window.replayPanel().world();
        await("a generation is replayed", () -> onEdt(() -> model.replayed() != null && player.step() > 0));
        refocus(world);
        key(KeyEvent.VK_SPACE, 0);
        await("Space pauses", () -> onEdt(() -> !player.playing()));
        await("the replay is simulated to its end", () -> onEdt(() -> player.track().complete()));

        javax.swing.JSlider seek = window.replayPanel().seekBar();
        java.awt.Point from = onEdt(() -> sliderPoint(seek, seek.getValue()));
        java.awt.Point to = onEdt(() -> sliderPoint(seek, target));
        robot.mouseMove(from.x, from.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int i = 1; i <= 10; i++) {
            robot.mouseMove(from.x + (to.x - from.x) * i / 10, to.y);
        }
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        int dragged = onEdt(player::step);
        check(Math.abs(dragged - target) < 100, "the drag seeks near step " + target + ": " + dragged);
        check(onEdt(() -> !player.playing()), "seeking keeps the replay paused");
        refocus(world);
        int steps = 0;
        while (onEdt(player::step) != target && steps++ < 200) {
            int delta = target - onEdt(player::step);
            int shift = Math.abs(delta) >= 60 ? InputEvent.SHIFT_DOWN_MASK : 0;
            key(delta > 0 ? KeyEvent.VK_RIGHT : KeyEvent.VK_LEFT, shift);
        }
        check(onEdt(player::step) == target, "Left and Right step to " + target + ": " + onEdt(player::step));
        ReplayFrame seen = onEdt(world::frame);
        net.geneticreanimation.sim.ReplayTrack alone = onEdt(() -> model.replayed().track());
        alone.simulate();
        ReplayFrame stopped = alone.frame(target);
        check(seen.step() == target && Double.compare(seen.fitness(), stopped.fitness()) == 0
                && java.util.Arrays.equals(seen.pose().xPx(), stopped.pose().xPx())
                && java.util.Arrays.equals(seen.pose().yPx(), stopped.pose().yPx())
                && java.util.Arrays.equals(seen.pose().angle(), stopped.pose().angle())
                && java.util.Arrays.equals(seen.brain().nodes(), stopped.brain().nodes()),
                "the frame at step " + target + " is a replay's stopped at " + target);
        String readout = onEdt(() -> find(window.replayPanel(), javax.swing.JLabel.class, "readout").getText());
        check(readout.startsWith("step " + target + " / "), "the readout says the step: " + readout);

        SwingUtilities.invokeAndWait(() -> player.setSpeed(ReplaySpeed.QUADRUPLE));
        key(KeyEvent.VK_ADD, 0);
        await("numpad + is faster: 8x", () -> onEdt(() -> player.speed() == ReplaySpeed.EIGHT));
        key(KeyEvent.VK_SUBTRACT, 0);
        await("numpad - is slower", () -> onEdt(() -> player.speed() == ReplaySpeed.QUADRUPLE));
        key(KeyEvent.VK_EQUALS, InputEvent.SHIFT_DOWN_MASK);
        await("+ is faster", () -> onEdt(() -> player.speed() == ReplaySpeed.EIGHT));

        java.awt.Point centre = onEdt(() -> {
            java.awt.Point origin = world.getLocationOnScreen();
            return new java.awt.Point(origin.x + world.getWidth() / 2, origin.y + world.getHeight() / 2);
        });
        robot.mouseMove(centre.x, centre.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        for (int i = 1; i <= 10; i++) {
            robot.mouseMove(centre.x - 15 * i, centre.y);
        }
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        await("a drag pans the world", () -> onEdt(world::panned));
        key(KeyEvent.VK_F, 0);
        await("F follows the worm again", () -> onEdt(() -> !world.panned()));
    }

    /**
     * In a settings field, Ctrl+Shift+O opens its dialog (instead of turning the text right to
     * left), and the arrows move the caret (instead of stepping the replay).
     */
    static void shortcutsInASettingsField(Path run) throws Exception {
        openWindow(showing(run));
        ViewerModel model = window.model();
        await("a generation is replayed", () -> onEdt(() -> model.replayed() != null));
        javax.swing.JTextField field = onEdt(() -> all(window.settingsPanel(), javax.swing.JTextField.class).get(0));
        refocus(field);
        dialogKey(KeyEvent.VK_O, InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK,
                "Evolve from a population file", field);
        check(onEdt(() -> field.getComponentOrientation().isLeftToRight()), "the field's text stays left to right");
        SwingUtilities.invokeAndWait(() -> {
            model.player().stepBy(0);
            field.setCaretPosition(0);
        });
        int step = onEdt(model.player()::step);
        key(KeyEvent.VK_RIGHT, 0);
        check(onEdt(field::getCaretPosition) == 1, "Right moves the caret");
        check(onEdt(model.player()::step) == step, "and leaves the replay where it was");

        key(KeyEvent.VK_F1, 0);
        JDialog keys = awaitDialog("Keys");
        String listed = messageOf(keys).replace('\n', ' ');
        check(listed.contains("Ctrl+Shift+R: Continue run") && listed.contains("F1: Keys")
                && listed.contains("Right: Step on"), "Help > Keys lists every key: " + listed);
        close(keys);
    }

    /** The point on screen of {@code slider}'s track at {@code value}. */
    private static java.awt.Point sliderPoint(javax.swing.JSlider slider, int value) {
        javax.swing.plaf.basic.BasicSliderUI ui = (javax.swing.plaf.basic.BasicSliderUI) slider.getUI();
        int x = 0;
        while (x < slider.getWidth() && ui.valueForXPosition(x) < value) {
            x++;
        }
        java.awt.Point origin = slider.getLocationOnScreen();
        return new java.awt.Point(origin.x + x, origin.y + slider.getHeight() / 2);
    }

    /** The component of {@code type} named {@code name} in {@code root}. */
    static <T extends Component> T find(Container root, Class<T> type, String name) {
        for (T c : all(root, type)) {
            if (name.equals(c.getName())) {
                return c;
            }
        }
        throw new AssertionError("no " + type.getSimpleName() + " named " + name);
    }

    private static String worldCaption() {
        ReplayFrame frame = window.replayPanel().world().frame();
        return frame == null ? null : frame.caption();
    }

    /** Clicks row {@code index} of the generation list with the real mouse; the pointer stays over the list. */
    private static void clickRow(int index) throws Exception {
        java.awt.Point at = onEdt(() -> {
            JList<Generation> rows = window.generationList().rows();
            java.awt.Rectangle cell = rows.getCellBounds(index, index);
            java.awt.Point origin = rows.getLocationOnScreen();
            return new java.awt.Point(origin.x + cell.x + cell.width / 2, origin.y + cell.y + cell.height / 2);
        });
        robot.mouseMove(at.x, at.y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
    }

    /** Chooses {@code file} in the file chooser of {@code dialog}, as typing its name and Enter does. */
    private static void choose(JDialog dialog, Path file) throws Exception {
        JFileChooser chooser = find(dialog, JFileChooser.class);
        SwingUtilities.invokeLater(() -> {
            chooser.setSelectedFile(file.toFile());
            chooser.approveSelection();
        });
        await("the chooser is gone", () -> onEdt(() -> !dialog.isShowing()));
    }

    // ---- helpers ----------------------------------------------------------------------------

    /** Presses a shortcut that opens a dialog, checks its title, closes it with Escape and focuses {@code focus} again. */
    private static void dialogKey(int code, int modifiers, String title, Component focus) throws Exception {
        key(code, modifiers);
        JDialog dialog = awaitDialog(title);
        key(KeyEvent.VK_ESCAPE, 0);
        await("Escape closes '" + title + "'", () -> onEdt(() -> !dialog.isShowing()));
        refocus(focus);
    }

    /** Gives {@code focus} the keyboard focus again, the window first (no window manager does it here). */
    private static void refocus(Component focus) throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            window.toFront();
            window.requestFocus();
            focus.requestFocus();
        });
        await("the focus is back in " + focus.getClass().getSimpleName(), () -> onEdt(focus::isFocusOwner));
    }

    private static void key(int code, int modifiers) {
        List<Integer> held = new ArrayList<>();
        if ((modifiers & InputEvent.CTRL_DOWN_MASK) != 0) {
            held.add(KeyEvent.VK_CONTROL);
        }
        if ((modifiers & InputEvent.SHIFT_DOWN_MASK) != 0) {
            held.add(KeyEvent.VK_SHIFT);
        }
        held.forEach(robot::keyPress);
        robot.keyPress(code);
        robot.keyRelease(code);
        for (int i = held.size() - 1; i >= 0; i--) {
            robot.keyRelease(held.get(i));
        }
        robot.waitForIdle();
    }

    static JDialog awaitDialog(String title) throws Exception {
        AtomicReference<JDialog> found = new AtomicReference<>();
        await("a dialog '" + title + "'", () -> onEdt(() -> {
            for (Window w : Window.getWindows()) {
                if (w instanceof JDialog d && d.isShowing() && title.equals(d.getTitle())) {
                    found.set(d);
                    return true;
                }
            }
            return false;
        }));
        return found.get();
    }

    private static String messageOf(JDialog dialog) throws Exception {
        return onEdt(() -> String.valueOf(find(dialog, JOptionPane.class).getMessage()));
    }

    private static void press(JDialog dialog, String label) throws Exception {
        AbstractButton button = onEdt(() -> {
            for (AbstractButton b : all(dialog, AbstractButton.class)) {
                if (label.equals(b.getText())) {
                    return b;
                }
            }
            throw new AssertionError("no button '" + label + "'");
        });
        SwingUtilities.invokeLater(button::doClick);
    }

    private static void close(JDialog dialog) throws Exception {
        SwingUtilities.invokeLater(() -> find(dialog, JOptionPane.class).setValue(JOptionPane.OK_OPTION));
        await("the dialog is gone", () -> onEdt(() -> !dialog.isShowing()));
    }

    static <T> T find(Container root, Class<T> type) {
        List<T> found = all(root, type);
        if (found.isEmpty()) {
            throw new AssertionError("no " + type.getSimpleName() + " in " + root);
        }
        return found.get(0);
    }

    static <T> List<T> all(Container root, Class<T> type) {
        List<T> found = new ArrayList<>();
        for (Component c : root.getComponents()) {
            if (type.isInstance(c)) {
                found.add(type.cast(c));
            }
            if (c instanceof Container inner) {
                found.addAll(all(inner, type));
            }
        }
        return found;
    }

    interface Check {
        boolean holds() throws Exception;
    }

    static void await(String what, Check condition) throws Exception {
        long end = System.nanoTime() + PATIENCE_MS * 1_000_000;
        while (!condition.holds()) {
            if (System.nanoTime() > end) {
                throw new AssertionError("never happened: " + what);
            }
            Thread.sleep(20);
        }
    }

    static void check(boolean condition, String what) {
        if (!condition) {
            throw new AssertionError("not so: " + what);
        }
    }

    static <T> T onEdt(Callable<T> query) throws Exception {
        AtomicReference<T> result = new AtomicReference<>();
        AtomicReference<Exception> failure = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            try {
                result.set(query.call());
            } catch (Exception e) {
                failure.set(e);
            }
        });
        if (failure.get() != null) {
            throw failure.get();
        }
        return result.get();
    }

}
