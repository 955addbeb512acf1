package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.Consumer;
import javax.swing.Action;
import javax.swing.JFrame;
import javax.swing.JMenuBar;
import javax.swing.JPanel;
import javax.swing.JPopupMenu;
import javax.swing.JSplitPane;
import javax.swing.KeyStroke;
import javax.swing.ToolTipManager;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.render.WormIcon;

/**
 * The viewer's window: settings and generations on the left, the replayed animal above the
 * fitness chart, a status line at the bottom, and menus whose shortcuts drive everything,
 * wherever the focus is. It builds the views over one {@link ViewerModel} and wires the
 * actions to the model's methods; the views draw from the model, and what the window does when
 * scripted (start at once, screenshot, close) is its {@link Script}'s.
 *
 * <p>Confined to the Event Dispatch Thread.
 */
final class MainWindow extends JFrame {
    private final ViewerRequest request;
    private final Consumer<String> onClosed;
    private final ViewerModel model;
    private final SettingsPanel settings;
    private final GenerationList generationList;
    private final ReplayPanel replay;
    private final ChartView chart;
    /** The views placed beside the chart, as their registry entries say. */
    private final PlacedViews besideChart;
    private final StatusBar status;
    private final FileActions files;
    private final CardActions cards;
    private final Action start = Shortcuts.action("Start", KeyStroke.getKeyStroke(KeyEvent.VK_F5, 0), e -> startRun(),
            "Start evolving with these settings (F5)");
    private final Action pause;
    private final Action stop;
    private final List<Action> allActions = new ArrayList<>();
    private final Script script;
    private final BodyMenu bodies;
    private boolean wasBusy;

    /** @param onClosed told, once the window is gone, the problem that ended a scripted run (null if none) */
    MainWindow(ViewerRequest request, Consumer<String> onClosed) {
        super("Genetic Reanimation");
        // Menus, combo boxes and tooltips open as windows of their own, not drawn inside this
        // one: the world view draws its frames straight onto the window (WorldView.paintOnScreen),
        // which would draw over a pop-up drawn inside it. Set before any component is made.
        JPopupMenu.setDefaultLightWeightPopupEnabled(false);
        ToolTipManager.sharedInstance().setLightWeightPopupEnabled(false);
        this.request = request;
        this.onClosed = onClosed;
        this.model = new ViewerModel(request.version());
        request.views().forEach(view -> model.setShown(view, true));
        this.settings = new SettingsPanel(request.settings(), request.threads(), request.runFolder());
        this.generationList = new GenerationList(model);
        this.replay = new ReplayPanel(model);
        this.chart = new ChartView(model);
        this.besideChart = new PlacedViews(View.Place.BESIDE_CHART, model, replay.world());
        this.status = new StatusBar(model);
        this.files = new FileActions(model, this, settings, chart.chart(), request.version());
        this.script = new Script(request, this, model, chart);
        this.cards = new CardActions(model, this, request.version(),
                CardActions.Shelves.of(net.geneticreanimation.io.Installation.current()));
        this.bodies = new BodyMenu(this, settings, model);
        pause = Shortcuts.action("Pause", KeyStroke.getKeyStroke(KeyEvent.VK_F6, 0), e -> model.togglePause(),
                "Pause after the running generation, or continue (F6)");
        stop = Shortcuts.action("Stop", KeyStroke.getKeyStroke(KeyEvent.VK_F5, InputEvent.SHIFT_DOWN_MASK),
                e -> model.stop(), "Stop the run, or stop watching one; finished generations stay on disk (Shift+F5)");
        setDefaultCloseOperation(DO_NOTHING_ON_CLOSE);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                if (mayClose()) {
                    model.stop();
                    dispose();
                }
            }

            @Override
            public void windowClosed(WindowEvent e) {
                model.dispose();
                files.dispose();
                cards.dispose();
                MainWindow.this.onClosed.accept(script.problem());
            }
        });
        model.addListener(new ModelListener() {
            @Override
            public void runStateChanged() {
                MainWindow.this.runStateChanged();
            }

            @Override
            public void historyShown() {
                showRunSettings();
            }

            @Override
            public void startPopulationChanged() {
                showStartPopulation();
            }

            @Override
            public void problem(String title, String message) {
                report(title, message);
            }

            @Override
            public void runEnded(Generation last, String runProblem) {
                if (runProblem != null && !script.active()) {
                    new FileDialogs(MainWindow.this).problem("Run failed", runProblem);
                }
                script.runEnded(last, runProblem);
            }
        });
        setIconImages(WormIcon.all());
        setJMenuBar(menus());
        List<Action> tools = new ArrayList<>(Arrays.asList(start, pause, stop, null));
        tools.addAll(files.toolBar());
        add(Shortcuts.toolBar(tools), BorderLayout.NORTH);
        add(layoutContent(), BorderLayout.CENTER);
        add(status, BorderLayout.SOUTH);
        cards.acceptDrops(getRootPane());
        Shortcuts.reserve(getContentPane(), allActions);
        Shortcuts.bindOtherKeys(getRootPane(), allActions);
        FocusCues.install(getContentPane());
        runStateChanged();
        setMinimumSize(new Dimension(900, 600));
        // Never larger than the screen's room for windows (1366 x 768 leaves less than 780 px).
        java.awt.Rectangle room = java.awt.GraphicsEnvironment.getLocalGraphicsEnvironment().getMaximumWindowBounds();
        setSize(Math.max(900, Math.min(1200, room.width)), Math.max(600, Math.min(780, room.height)));
        setLocationByPlatform(true);
    }

    /** Shows the window and does what the request asks at once: replay a file, open or continue a run, or start one. */
    void open() {
        setVisible(true);
        replay.world().requestFocusInWindow();
        ViewerRequest.Opening opening = request.opening();
        if (opening instanceof ViewerRequest.Show show) {
            model.open(show.run());
            script.opened(show.run());
        } else if (opening instanceof ViewerRequest.Resume resume) {
            int threads;
            try {
                threads = settings.threads();
            } catch (InvalidSettingException e) {
                report("Cannot continue", e.getMessage());
                return;
            }
            model.continueRun(resume.run(), threads);
        } else {
            if (opening instanceof ViewerRequest.Replay replayed) {
                model.openGenome(Replayable.of(replayed.genome()), replayingText(replayed.genome()));
            }
            if (script.active()) {
                startRun();
            }
        }
    }

    /** What the status line says of a genome file replayed: which of its individuals, and whose settings. */
    static String replayingText(net.geneticreanimation.io.SavedGenome saved) {
        return "Replaying " + saved.file() + ", its individual " + saved.index() + " (counted from 0; settings: "
                + saved.settingsSource() + "). Press F5 to evolve with these settings.";
    }

    /** Closing while a run evolves here stops it, so the user is asked first (unless scripted). */
    private boolean mayClose() {
        if (!model.evolving() || script.active()) {
            return true;
        }
        return new FileDialogs(this).confirm("Stop the run and close?", "A run is evolving into\n"
                + model.runDirectory() + "\nClosing stops it: the generation in progress is lost, every finished one"
                + " stays on disk,\nand " + StatusLine.CONTINUE_ACTION + " continues it later.", "Stop and close",
                "Cancel");
    }

    private JMenuBar menus() {
        ReplayPlayer player = model.player();
        Action quit = Shortcuts.action("Quit", KeyStroke.getKeyStroke(KeyEvent.VK_Q, InputEvent.CTRL_DOWN_MASK),
                e -> dispatchEvent(new WindowEvent(this, WindowEvent.WINDOW_CLOSING)));
        List<Action> file = new ArrayList<>(files.menu());
        file.add(null);
        file.addAll(cards.menu());
        file.addAll(Arrays.asList(null, quit));
        List<Action> evolution = List.of(start, pause, stop);
        List<Action> replaying = Arrays.asList(
                Shortcuts.unlessTyping("Play / pause", KeyStroke.getKeyStroke(KeyEvent.VK_SPACE, 0),
                        e -> player.togglePlaying()),
                Shortcuts.unlessTyping("Restart", KeyStroke.getKeyStroke(KeyEvent.VK_HOME, 0), e -> player.restart()),
                Shortcuts.withOtherKeys(Shortcuts.unlessTyping("Faster", KeyStroke.getKeyStroke(KeyEvent.VK_EQUALS, 0),
                        e -> replay.changeSpeed(true)), KeyStroke.getKeyStroke(KeyEvent.VK_ADD, 0),
                        KeyStroke.getKeyStroke(KeyEvent.VK_PLUS, 0),
                        KeyStroke.getKeyStroke(KeyEvent.VK_EQUALS, InputEvent.SHIFT_DOWN_MASK)),
                Shortcuts.withOtherKeys(Shortcuts.unlessTyping("Slower", KeyStroke.getKeyStroke(KeyEvent.VK_MINUS, 0),
                        e -> replay.changeSpeed(false)), KeyStroke.getKeyStroke(KeyEvent.VK_SUBTRACT, 0)),
                null,
                Shortcuts.unlessTyping("Step back", KeyStroke.getKeyStroke(KeyEvent.VK_LEFT, 0),
                        e -> replay.step(-1, false)),
                Shortcuts.unlessTyping("Step on", KeyStroke.getKeyStroke(KeyEvent.VK_RIGHT, 0),
                        e -> replay.step(1, false)),
                Shortcuts.unlessTyping("Back one second", KeyStroke.getKeyStroke(KeyEvent.VK_LEFT,
                        InputEvent.SHIFT_DOWN_MASK), e -> replay.step(-1, true)),
                Shortcuts.unlessTyping("On one second", KeyStroke.getKeyStroke(KeyEvent.VK_RIGHT,
                        InputEvent.SHIFT_DOWN_MASK), e -> replay.step(1, true)),
                null,
                Shortcuts.action("Previous generation", KeyStroke.getKeyStroke(KeyEvent.VK_PAGE_UP, 0),
                        e -> model.stepGeneration(-1)),
                Shortcuts.action("Next generation", KeyStroke.getKeyStroke(KeyEvent.VK_PAGE_DOWN, 0),
                        e -> model.stepGeneration(1)));
        WorldView world = replay.world();
        List<Action> view = new ArrayList<>();
        for (View optional : View.values()) {
            view.add(ViewActions.toggle(model, optional));
        }
        view.addAll(Arrays.asList(null,
                Shortcuts.action("Zoom in", KeyStroke.getKeyStroke(KeyEvent.VK_EQUALS, InputEvent.CTRL_DOWN_MASK),
                        e -> world.zoomBy(1.25)),
                Shortcuts.action("Zoom out", KeyStroke.getKeyStroke(KeyEvent.VK_MINUS, InputEvent.CTRL_DOWN_MASK),
                        e -> world.zoomBy(1 / 1.25)),
                Shortcuts.action("Original size", KeyStroke.getKeyStroke(KeyEvent.VK_0, InputEvent.CTRL_DOWN_MASK),
                        e -> world.setZoom(1)),
                ViewActions.follow(model, world)));
        List<Action> body = bodies.actions();
        for (List<Action> menu : List.of(file, evolution, replaying, view, body)) {
            allActions.addAll(menu);
        }
        // Read when asked, so the list of keys includes the Help menu's own.
        List<Action> help = HelpMenu.actions(this, allActions, request.version());
        allActions.addAll(help);
        return Shortcuts.menuBar(
                Shortcuts.menu("File", KeyEvent.VK_F, file),
                Shortcuts.menu("Evolution", KeyEvent.VK_E, evolution),
                Shortcuts.menu("Replay", KeyEvent.VK_R, replaying),
                Shortcuts.menu("View", KeyEvent.VK_V, view),
                Shortcuts.menu("Body", KeyEvent.VK_B, body),
                Shortcuts.menu("Help", KeyEvent.VK_H, help));
    }

    private JPanel layoutContent() {
        // The settings scroll when the window is too low for them and the list's rows at once.
        javax.swing.JScrollPane settingsScroll = new javax.swing.JScrollPane(settings,
                javax.swing.JScrollPane.VERTICAL_SCROLLBAR_AS_NEEDED, javax.swing.JScrollPane.HORIZONTAL_SCROLLBAR_NEVER);
        settingsScroll.setName("settings scroll");
        settingsScroll.setBorder(null);
        settingsScroll.getVerticalScrollBar().setUnitIncrement(16);
        settingsScroll.setMinimumSize(new Dimension(0, 120));
        JPanel left = new JPanel(new StackLayout());
        left.add(settingsScroll);
        left.add(generationList);
        // Room for the settings and a scroll bar beside them.
        left.setPreferredSize(new Dimension(Math.max(340, settings.getPreferredSize().width + 20), 600));
        // The views placed beside the chart (the population at a glance), when shown.
        JPanel below = new JPanel(new BorderLayout());
        below.add(chart, BorderLayout.CENTER);
        below.add(besideChart, BorderLayout.EAST);
        JSplitPane views = new JSplitPane(JSplitPane.VERTICAL_SPLIT, replay, below);
        views.setResizeWeight(0.45);
        views.setDividerLocation(330);
        JPanel content = new JPanel(new BorderLayout());
        content.add(left, BorderLayout.WEST);
        content.add(views, BorderLayout.CENTER);
        return content;
    }

    /** Starts a run with the settings in the fields, as Start does: for the body editor's Evolve this body. */
    void startEvolving() {
        startRun();
    }

    /** The Body menu, which opens the body editor. */
    BodyMenu bodies() {
        return bodies;
    }

    private void startRun() {
        if (model.busy()) {
            return;
        }
        RunConfig config;
        int threads;
        try {
            config = settings.config();
            threads = settings.threads();
        } catch (InvalidSettingException e) {
            report("Cannot start", e.getMessage());
            return;
        }
        Path directory = settings.runFolder().orElseGet(() -> RunFolder.newDefaultPath(config.seed(),
                java.time.LocalDateTime.now()));
        model.startRun(config, threads, directory);
    }

    private void runStateChanged() {
        boolean busy = model.busy();
        start.setEnabled(!busy);
        pause.setEnabled(model.evolving());
        pause.putValue(Action.NAME, model.state() == RunState.PAUSED ? "Continue" : "Pause");
        stop.setEnabled(busy);
        stop.putValue(Action.NAME, model.state() == RunState.WATCHED ? "Stop watching" : "Stop");
        settings.setEditable(!busy);
        if (wasBusy && !busy) {
            // The next run gets a new folder: never the one just written or watched.
            settings.clearRunFolder();
            showStartPopulation();
        }
        wasBusy = busy;
    }

    /** The run shown is another one: its settings fill the fields (read-only while it runs). */
    private void showRunSettings() {
        RunConfig config = model.runConfig();
        if (config != null) {
            int threads;
            try {
                threads = settings.threads();
            } catch (InvalidSettingException e) {
                threads = request.threads();
            }
            settings.show(config, threads);
            if (model.busy()) {
                settings.showRunFolder(model.runDirectory());
            }
        }
    }

    private void showStartPopulation() {
        model.startPopulation().ifPresentOrElse(start -> settings.fixPopulation(start.genomes().size()),
                () -> settings.releasePopulation(!model.busy()));
    }

    /** A problem that keeps something from happening: a dialog, or when scripted the problem that ends the script. */
    private void report(String title, String message) {
        if (script.active()) {
            script.fail(message);
        } else {
            new FileDialogs(this).problem(title, message);
        }
    }

    /** Waits until the latest run's thread has ended; call from any thread but the EDT, after a stop. */
    void awaitRunEnd() throws InterruptedException {
        model.awaitRunEnd();
    }

    ViewerModel model() {
        return model;
    }

    ReplayPanel replayPanel() {
        return replay;
    }

    GenerationList generationList() {
        return generationList;
    }

    FileActions files() {
        return files;
    }

    CardActions cards() {
        return cards;
    }

    SettingsPanel settingsPanel() {
        return settings;
    }

    ChartView chartView() {
        return chart;
    }

    PopulationView populationView() {
        return (PopulationView) besideChart.get(View.POPULATION);
    }
}
