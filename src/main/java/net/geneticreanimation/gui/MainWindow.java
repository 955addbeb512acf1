package net.geneticreanimation.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Graphics2D;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import java.util.Locale;
import java.util.function.Consumer;
import javax.imageio.ImageIO;
import javax.swing.Action;
import javax.swing.BorderFactory;
import javax.swing.InputMap;
import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.JMenuBar;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JSplitPane;
import javax.swing.KeyStroke;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunClaim;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.run.EvolutionRun;

/**
 * The viewer's window: settings and generations on the left, the replayed worm above the
 * fitness chart, a status line with the running generation's progress at the bottom, and
 * menus whose shortcuts drive everything. Evolution runs in an {@link EvolutionWorker}, replays
 * in a {@link ReplayPlayer}; this class only reacts to them on the Event Dispatch Thread.
 * File actions live in {@link FileActions}.
 *
 * <p>Confined to the Event Dispatch Thread.
 */
final class MainWindow extends JFrame implements EvolutionWorker.Listener {
    private final ViewerRequest request;
    private final Consumer<String> onClosed;
    private final SettingsPanel settings;
    private final GenerationList generationList = new GenerationList(this::chooseGeneration);
    private final ReplayPanel replay = new ReplayPanel(this::replayEnded);
    private final FitnessChart chart = new FitnessChart();
    private final StatusBar status = new StatusBar();
    private final FileActions files;
    private final List<Generation> generations = new ArrayList<>();
    private final Action start = Shortcuts.action("Start", KeyStroke.getKeyStroke(KeyEvent.VK_F5, 0), e -> startRun());
    private final Action pause = Shortcuts.action("Pause", KeyStroke.getKeyStroke(KeyEvent.VK_F6, 0), e -> togglePause());
    private final Action stop = Shortcuts.action("Stop", KeyStroke.getKeyStroke(KeyEvent.VK_F5, InputEvent.SHIFT_DOWN_MASK),
            e -> stopRun());
    private EvolutionWorker worker;
    /** The latest run's worker, for the thread that waits for the window to close. */
    private volatile EvolutionWorker lastWorker;
    /** A new run replaces whatever is replayed with its first generation's best, if following. */
    private boolean showFirstGeneration;
    private RunConfig runConfig;
    private Path runDirectory;
    private int runGenerations;
    private Replayable replayed;
    private Individual bestSoFar;
    private int bestSoFarGeneration;
    private double evaluationsPerSecond;
    private int running = -1;
    private boolean finishing;
    private String problem;

    /** @param onClosed told, once the window is gone, the problem that ended a scripted run (null if none) */
    MainWindow(ViewerRequest request, Consumer<String> onClosed) {
        super("Genetic Reanimation");
        this.request = request;
        this.onClosed = onClosed;
        this.settings = new SettingsPanel(request.settings(), request.threads(), request.runFolder());
        this.files = new FileActions(this, request.version());
        setDefaultCloseOperation(DISPOSE_ON_CLOSE);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                stopRun();
            }

            @Override
            public void windowClosed(WindowEvent e) {
                replay.player().dispose();
                files.dispose();
                MainWindow.this.onClosed.accept(problem);
            }
        });
        setJMenuBar(menus());
        add(Shortcuts.toolBar(Arrays.asList(start, pause, stop, null, files.openGenome(), files.evolveFrom(),
                files.resumeRun(), files.saveGenome(), files.exportChart(), files.recordGif())), BorderLayout.NORTH);
        add(layoutContent(), BorderLayout.CENTER);
        add(status, BorderLayout.SOUTH);
        pause.setEnabled(false);
        stop.setEnabled(false);
        start.putValue(Action.SHORT_DESCRIPTION, "Start evolving with these settings (F5)");
        pause.putValue(Action.SHORT_DESCRIPTION, "Pause or resume after the running generation (F6)");
        stop.putValue(Action.SHORT_DESCRIPTION, "Stop the run; finished generations stay on disk (Shift+F5)");
        setMinimumSize(new Dimension(900, 600));
        setSize(1200, 780);
        setLocationByPlatform(true);
    }

    /** Shows the window and does what the request asks at once: replay a file, or start a scripted run. */
    void open() {
        setVisible(true);
        replay.world().requestFocusInWindow();
        request.replay().ifPresent(saved -> {
            settings.show(saved.config(), request.threads());
            replay(Replayable.of(saved));
            status.setText("Replaying " + saved.file() + " #" + saved.index() + " (settings: "
                    + saved.settingsSource() + "). Press F5 to evolve with these settings.");
        });
        if (request.resume().isPresent()) {
            resume(request.resume().get());
        } else if (request.startsAtOnce()) {
            startRun();
        }
    }

    private JMenuBar menus() {
        ReplayPlayer player = replay.player();
        Action quit = Shortcuts.action("Quit", KeyStroke.getKeyStroke(KeyEvent.VK_Q, InputEvent.CTRL_DOWN_MASK),
                e -> dispatchEvent(new WindowEvent(this, WindowEvent.WINDOW_CLOSING)));
        return Shortcuts.menuBar(
                Shortcuts.menu("File", KeyEvent.VK_F, Arrays.asList(files.openGenome(), files.evolveFrom(),
                        files.resumeRun(), files.saveGenome(), files.saveBest(), files.exportChart(), files.recordGif(),
                        null, quit)),
                Shortcuts.menu("Evolution", KeyEvent.VK_E, List.of(start, pause, stop)),
                Shortcuts.menu("Replay", KeyEvent.VK_R, Arrays.asList(
                        Shortcuts.unlessTyping("Play / pause", KeyStroke.getKeyStroke(KeyEvent.VK_SPACE, 0),
                                e -> player.togglePlaying()),
                        Shortcuts.action("Restart", KeyStroke.getKeyStroke(KeyEvent.VK_HOME, 0), e -> player.restart()),
                        Shortcuts.unlessTyping("Faster", KeyStroke.getKeyStroke(KeyEvent.VK_EQUALS, 0),
                                e -> replay.changeSpeed(true)),
                        Shortcuts.unlessTyping("Slower", KeyStroke.getKeyStroke(KeyEvent.VK_MINUS, 0),
                                e -> replay.changeSpeed(false)),
                        null,
                        Shortcuts.action("Previous generation", KeyStroke.getKeyStroke(KeyEvent.VK_PAGE_UP, 0),
                                e -> stepGeneration(-1)),
                        Shortcuts.action("Next generation", KeyStroke.getKeyStroke(KeyEvent.VK_PAGE_DOWN, 0),
                                e -> stepGeneration(1)))));
    }

    private JPanel layoutContent() {
        JPanel left = new JPanel(new BorderLayout());
        left.add(settings, BorderLayout.NORTH);
        left.add(generationList, BorderLayout.CENTER);
        left.setPreferredSize(new Dimension(290, 600));
        JPanel chartPanel = new JPanel(new BorderLayout());
        chartPanel.add(chart.component(this::chooseGeneration), BorderLayout.CENTER);
        chartPanel.setBorder(BorderFactory.createEmptyBorder(2, 2, 2, 2));
        JSplitPane views = new JSplitPane(JSplitPane.VERTICAL_SPLIT, replay, chartPanel);
        views.setResizeWeight(0.45);
        // A split pane takes F6 and F8 for itself; F6 is Pause here.
        InputMap keys = views.getInputMap(JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT);
        keys.put(KeyStroke.getKeyStroke(KeyEvent.VK_F6, 0), "none");
        keys.put(KeyStroke.getKeyStroke(KeyEvent.VK_F8, 0), "none");
        views.setDividerLocation(330);
        JPanel content = new JPanel(new BorderLayout());
        content.add(left, BorderLayout.WEST);
        content.add(views, BorderLayout.CENTER);
        return content;
    }

    private void startRun() {
        if (worker != null) {
            return;
        }
        RunConfig config;
        int threads;
        try {
            config = settings.config();
            threads = settings.threads();
        } catch (InvalidSettingException e) {
            files.showProblem("Cannot start", e.getMessage());
            return;
        }
        Optional<String> misfit = files.startPopulationMisfit(config);
        if (misfit.isPresent()) {
            files.showProblem("Cannot start", misfit.get());
            return;
        }
        Path directory = settings.runFolder().orElseGet(() -> RunFolder.newDefaultPath(config.seed(), java.time.LocalDateTime.now()));
        RunFolder folder;
        try {
            folder = files.createRunFolder(directory, config);
        } catch (IOException e) {
            files.showProblem("Cannot start", "cannot write the run folder: " + e.getMessage());
            return;
        }
        begin(config, folder.directory(), List.of(),
                new EvolutionWorker(new EvolutionRun(config, folder, threads), files.takeStartPopulation(), this),
                "Evolving into " + folder.directory() + " ...");
    }

    /**
     * Continues a saved run as {@code evolve --resume} does, with the threads of the settings
     * panel: shows its settings (read-only) and the generations already in its folder, then
     * evolves on from the last complete one. A run that is complete, or that another process
     * is writing, gets a dialog and changes nothing.
     */
    void resume(ResumedRun saved) {
        if (!isDisplayable()) {
            return; // closed while the run was being read
        }
        if (worker != null) {
            report("Cannot resume", "a run is going; stop it first");
            return;
        }
        if (saved.finished()) {
            status.setText("Nothing to resume in " + saved.point().folder().directory() + ".");
            JOptionPane.showMessageDialog(this, saved.finishedText(), "Nothing to resume",
                    JOptionPane.INFORMATION_MESSAGE);
            return;
        }
        ResumePoint point = saved.point();
        int threads;
        try {
            threads = settings.threads();
            // Claimed and let go at once, so that a folder another process writes changes nothing here;
            // the run claims it again for as long as it writes.
            RunClaim.take(point.folder()).close();
        } catch (InvalidSettingException | RunClaim.Busy e) {
            report("Cannot resume", e.getMessage());
            return;
        } catch (IOException e) {
            report("Cannot resume", "cannot write the run folder: " + e.getMessage());
            return;
        }
        RunConfig config = point.config();
        files.forgetStartPopulation();
        settings.releasePopulation(false);
        settings.show(config, threads);
        settings.showRunFolder(point.folder().directory());
        begin(config, point.folder().directory(), saved.generations(),
                new EvolutionWorker(EvolutionRun.resuming(point, threads), point, this),
                "Resuming " + point.folder().directory() + " at generation " + point.nextGeneration() + " of "
                        + config.generations() + " ...");
    }

    /** Shows a new or resumed run with the generations it already has and starts its worker. */
    private void begin(RunConfig config, Path directory, List<Generation> history, EvolutionWorker next,
                       String text) {
        runConfig = config;
        runDirectory = directory;
        runGenerations = config.generations();
        generations.clear();
        generationList.clear();
        chart.clear(config.ga().populationSize());
        bestSoFar = null;
        history.forEach(this::addGeneration);
        settings.setEditable(false);
        worker = next;
        lastWorker = worker;
        showFirstGeneration = history.isEmpty();
        start.setEnabled(false);
        pause.setEnabled(true);
        pause.putValue(Action.NAME, "Pause");
        stop.setEnabled(true);
        status.setText(text);
        worker.start();
        if (!history.isEmpty() && replay.followsLatest()) {
            replayGeneration(history.get(history.size() - 1).number());
        }
    }

    /** A problem that keeps a run from starting: a dialog, or when scripted the problem that ends the program. */
    private void report(String title, String message) {
        status.setText(title + ": " + message + ".");
        if (request.startsAtOnce()) {
            problem = message;
            closeIfScripted();
        } else {
            files.showProblem(title, message);
        }
    }

    /** Adds a finished generation to the list, the chart and the best so far. */
    private void addGeneration(Generation generation) {
        generations.add(generation);
        generationList.add(generation);
        chart.add(generation);
        Individual best = generation.best();
        if (bestSoFar == null || best.fitness() > bestSoFar.fitness()) {
            bestSoFar = best;
            bestSoFarGeneration = generation.number();
        }
    }

    private void togglePause() {
        if (worker == null) {
            return;
        }
        boolean nowPaused = !worker.paused();
        worker.setPaused(nowPaused);
        pause.putValue(Action.NAME, nowPaused ? "Continue" : "Pause");
        updateStatus();
    }

    private void stopRun() {
        if (worker != null) {
            worker.stop();
        }
    }

    @Override
    public void generationStarted(int number, int evaluations) {
        running = number;
        status.generationStarted(number, evaluations);
        updateStatus();
    }

    @Override
    public void evaluated(int done) {
        status.evaluated(done);
    }

    @Override
    public void generationDone(Generation generation, double rate) {
        addGeneration(generation);
        evaluationsPerSecond = rate;
        status.generationDone();
        updateStatus();
        boolean idle = replay.player().track() == null || replay.player().atEnd() || showFirstGeneration;
        showFirstGeneration = false;
        if (replay.followsLatest() && idle && !finishing) {
            replayGeneration(generation.number());
        }
    }

    @Override
    public void ended(Generation last, boolean stopped, String runProblem) {
        chart.flush();
        worker = null;
        running = -1;
        settings.setEditable(true);
        settings.releasePopulation(true);
        settings.clearRunFolder();
        start.setEnabled(true);
        pause.setEnabled(false);
        pause.putValue(Action.NAME, "Pause");
        stop.setEnabled(false);
        status.runEnded(stopped ? "stopped" : runProblem != null ? "failed" : "done");
        String where = " Files: " + runDirectory;
        if (runProblem != null) {
            problem = runProblem;
            status.setText("Run failed: " + runProblem + "." + where);
            if (!request.startsAtOnce()) {
                files.showProblem("Run failed", runProblem);
            }
        } else {
            status.setText((stopped ? "Stopped after " + generations.size() + " generations."
                    : "Done: " + generations.size() + " generations.") + bestText() + where);
        }
        if (request.startsAtOnce()) {
            finishScripted(last);
        }
    }

    /** A scripted run is over: replay the last best to its end, then screenshot and exit (see {@link #replayEnded}). */
    private void finishScripted(Generation last) {
        if (last == null || problem != null || runConfig.lifespan() > ReplayTrack.MAX_STEPS) {
            request.screenshot().filter(file -> problem == null).ifPresent(this::saveScreenshot);
            closeIfScripted();
            return;
        }
        finishing = true;
        replay.player().setSpeed(ReplaySpeed.FASTEST);
        replayGeneration(last.number());
    }

    private void replayEnded() {
        if (finishing) {
            finishing = false;
            replay.player().setSpeed(ReplaySpeed.NORMAL);
            replay.player().showEnd();
            request.screenshot().ifPresent(this::saveScreenshot);
            closeIfScripted();
            return;
        }
        if (replay.followsLatest() && !generations.isEmpty()) {
            int newest = generations.get(generations.size() - 1).number();
            if (replayed == null || replayed.generation() != newest) {
                replayGeneration(newest);
            }
        }
    }

    private void closeIfScripted() {
        if (request.exitWhenDone()) {
            dispose();
        }
    }

    private void saveScreenshot(Path file) {
        chart.flush();
        validate();
        BufferedImage image = new BufferedImage(getRootPane().getWidth(), getRootPane().getHeight(),
                BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        getRootPane().paint(g);
        g.dispose();
        try {
            ByteArrayOutputStream png = new ByteArrayOutputStream();
            ImageIO.write(image, "png", png);
            AtomicFiles.write(file, png.toByteArray());
            status.setText("Screenshot saved to " + file);
        } catch (IOException e) {
            problem = "cannot write the screenshot " + file + ": " + e.getMessage();
        }
    }

    private String bestText() {
        return bestSoFar == null ? "" : String.format(Locale.ROOT, " Best so far %.2f (generation %d).",
                bestSoFar.fitness(), bestSoFarGeneration);
    }

    private void updateStatus() {
        if (worker == null) {
            return;
        }
        StringBuilder text = new StringBuilder();
        if (worker.paused()) {
            text.append(running >= 0 && generations.size() > running ? "Paused after generation " + running + "."
                    : "Pausing after this generation.");
        } else {
            text.append("Generation ").append(running).append(" of ").append(runGenerations - 1).append('.');
        }
        if (evaluationsPerSecond > 0) {
            text.append(String.format(Locale.ROOT, " %.1f evaluations/s.", evaluationsPerSecond));
        }
        text.append(bestText());
        status.setText(text.toString());
    }

    private void chooseGeneration(int number) {
        replay.setFollowsLatest(false);
        replayGeneration(number);
    }

    /** Replays what the user chose, and stops following the newest generation so it stays. */
    void replayChosen(Replayable chosen) {
        replay.setFollowsLatest(false);
        replay(chosen);
    }

    private void stepGeneration(int delta) {
        if (generations.isEmpty()) {
            return;
        }
        int current = replayed != null && replayed.generation() >= 0 ? replayed.generation()
                : generations.get(generations.size() - 1).number();
        int next = Math.max(generations.get(0).number(),
                Math.min(current + delta, generations.get(generations.size() - 1).number()));
        chooseGeneration(next);
    }

    private void replayGeneration(int number) {
        for (Generation generation : generations) {
            if (generation.number() == number) {
                Individual best = generation.best();
                replay(new Replayable("generation " + number + ", best", number, best.genome(), best.fitness(),
                        runConfig));
                return;
            }
        }
    }

    /** Replays {@code next} from its start. */
    void replay(Replayable next) {
        if (!next.replayable()) {
            files.showProblem("Cannot replay", "a life span of " + next.config().lifespan()
                    + " steps is too long to replay; at most " + ReplayTrack.MAX_STEPS);
            return;
        }
        replayed = next;
        generationList.highlight(next.generation());
        chart.select(next.generation());
        replay.player().play(next.track());
    }

    /** Waits until the latest run's thread has ended; call from any thread but the EDT, after a stop. */
    void awaitRunEnd() throws InterruptedException {
        EvolutionWorker latest = lastWorker;
        if (latest != null) {
            latest.awaitEnd();
        }
    }

    /** The fittest genome of the run shown so far, or null before its first generation. */
    Replayable bestSoFar() {
        return bestSoFar == null ? null : new Replayable("best so far", bestSoFarGeneration, bestSoFar.genome(),
                bestSoFar.fitness(), runConfig);
    }

    /** What is replayed now, or null. */
    Replayable replayed() {
        return replayed;
    }

    ReplayTrack replayedTrack() {
        return replay.player().track();
    }

    FitnessChart chart() {
        return chart;
    }

    SettingsPanel settings() {
        return settings;
    }

    boolean running() {
        return worker != null;
    }

    void setStatus(String text) {
        status.setText(text);
    }
}
