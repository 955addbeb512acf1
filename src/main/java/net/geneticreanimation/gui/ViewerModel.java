package net.geneticreanimation.gui;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.EnumSet;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.io.RunClaim;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.render.RecordingLife;
import net.geneticreanimation.render.ReplayTrack;
import net.geneticreanimation.run.EvolutionRun;

/**
 * What the window shows and runs, without a single widget: the run shown (its settings,
 * folder and generations, each stored here once), whether it is evolving, paused, watched
 * while another process writes it, or at rest; the generation's progress; what is replayed
 * and whether the newest generation is followed; the starting population chosen for the next
 * run; the status line. Views draw from it and hear of its {@link Change}s; actions only call
 * its methods. Evolution runs in an {@link EvolutionWorker}, replays in the {@link ReplayPlayer}
 * it owns, a watched run in a {@link RunWatcher}; all report here on the Event Dispatch Thread.
 *
 * <p>Confined to the Event Dispatch Thread.
 */
final class ViewerModel implements EvolutionWorker.Listener, RunWatcher.Listener {
    /** What changed, for the views to redraw. */
    enum Change {
        /** The run shown is another one, or its history was replaced: redraw list and chart. */
        HISTORY,
        /** One generation was added at the end of {@link #generations()}. */
        GENERATION_ADDED,
        /** Something else is replayed ({@link #replayed()}). */
        REPLAYED,
        /** The run's state changed: started, paused, continued, ended, watched. */
        RUN_STATE,
        /** The running generation's progress. */
        PROGRESS,
        /** The status line's text. */
        STATUS,
        /** Whether the newest generation is followed. */
        FOLLOW,
        /** The starting population chosen for the next run. */
        START_POPULATION,
        /** Which optional views are shown ({@link #shows}). */
        VIEWS
    }


    /** What the run shown is doing. */
    enum RunState {
        /** Nothing runs: no run, or a run finished, stopped or opened from a folder. */
        AT_REST,
        EVOLVING,
        /** Evolving, but waiting before the next generation. */
        PAUSED,
        /** Another process writes the run; its new generations are shown as they appear. */
        WATCHED
    }

    /** Hears of the model, on the Event Dispatch Thread. */
    interface Listener {
        default void changed(Change change) {
        }

        /** A problem the user must hear of: a dialog, or the end of a scripted run. */
        default void problem(String title, String message) {
        }

        /** A run evolved here ended; {@code problem} is null unless it failed. */
        default void runEnded(Generation last, String problem) {
        }
    }

    /** A population read from a file for the next run to start from. */
    /** The bytes are the file's as read, kept for the run folder's copy; shared, not copied: read them only. */
    record StartPopulation(Path file, List<Genome> genomes, byte[] bytes) {
        StartPopulation {
            genomes = List.copyOf(genomes);
        }
    }

    private static final String REPLAYING = "Replaying ";
    /** How many generations' time before the replay ends the running evolution starts keeping lives. */
    static final double GENERATIONS_KEPT_AHEAD = 3;
    private final String version;
    private final List<Listener> listeners = new ArrayList<>();
    private final List<Generation> generations = new ArrayList<>();
    private final ReplayPlayer player;
    private RunState state = RunState.AT_REST;
    private RunConfig runConfig;
    private Path runDirectory;
    private Individual bestSoFar;
    private int bestSoFarGeneration;
    private Replayable replayed;
    /** The newest generation's lives as the run simulated them, by individual (null where not kept). */
    private List<ReplayTrack> newestLives = List.of();
    /** The running evolution's lives, kept only when the replay will soon want them (see {@link #keepLivesIfSoonShown}); null if none. */
    private RecordingLife keptLives;
    private int newestLivesGeneration = -1;
    private boolean followNewest = true;
    private final EnumSet<View> shown = EnumSet.noneOf(View.class);
    private boolean held;
    private boolean showFirstGeneration;
    private EvolutionWorker worker;
    /** The latest run's worker, for the thread that waits for the window to close. */
    private volatile EvolutionWorker lastWorker;
    private RunWatcher watcher;
    private int running = -1;
    private int evaluated;
    private int evaluations;
    private double evaluationsPerSecond;
    private StartPopulation start;
    private String status = "Ready. Press F5 to start evolving.";
    private String message;

    ViewerModel(String version) {
        this.version = version;
        this.player = new ReplayPlayer(this::replayEnded);
    }

    void addListener(Listener listener) {
        listeners.add(listener);
    }

    private void fire(Change change) {
        for (Listener listener : List.copyOf(listeners)) {
            listener.changed(change);
        }
    }

    private void problem(String title, String text) {
        setMessage(title + ": " + text + ".");
        for (Listener listener : List.copyOf(listeners)) {
            listener.problem(title, text);
        }
    }

    // ---- the run ----------------------------------------------------------------------------

    /**
     * Starts a new run of {@code config} into {@code directory}, from the chosen starting
     * population if there is one (which the run then takes, and records in its folder), else
     * from the seed.
     */
    void startRun(RunConfig config, int threads, Path directory) {
        if (busy()) {
            problem("Cannot start", "a run is going; stop it first");
            return;
        }
        String why = whyNotNewRunFolder(directory);
        if (why != null) {
            problem("Cannot start", why);
            return;
        }
        StartPopulation from = start;
        if (from != null && from.genomes().get(0).length() != config.genomeLength()) {
            problem("Cannot start", from.file() + " holds genomes of " + from.genomes().get(0).length()
                    + " weights, but the settings need " + config.genomeLength() + " (" + config.brainSettings() + ")");
            return;
        }
        RunFolder folder;
        try {
            folder = RunFolder.create(directory, config, version, from == null ? null : from.bytes());
        } catch (IOException e) {
            problem("Cannot start", e.getMessage());
            return;
        }
        start = null;
        fire(Change.START_POPULATION);
        show(config, folder.directory(), List.of());
        showFirstGeneration = true;
        RecordingLife lives = keptLives(config);
        EvolutionRun run = lives == null ? new EvolutionRun(config, folder, threads)
                : new EvolutionRun(config, folder, threads, lives);
        begin(new EvolutionWorker(run, from == null ? null : from.genomes(), lives, this),
                "Evolving into " + folder.directory() + " ...");
    }

    /** Why a new run must not write into {@code directory}, or null: only a new or empty folder will do. */
    static String whyNotNewRunFolder(Path directory) {
        if (!Files.exists(directory)) {
            return null;
        }
        if (!Files.isDirectory(directory)) {
            return directory + ": is a file, not a folder; choose a new or empty run folder";
        }
        if (Files.exists(directory.resolve(RunFolder.SETTINGS))) {
            return directory + ": already holds a run; choose a new or empty run folder, or open that run"
                    + " (File > Open run) to look at it or continue it";
        }
        try (DirectoryStream<Path> files = Files.newDirectoryStream(directory)) {
            if (files.iterator().hasNext()) {
                return directory + ": is not empty and is not a run folder; a new run needs a new or empty folder,"
                        + " so that it never writes among other files";
            }
        } catch (IOException e) {
            return directory + ": cannot read the folder: " + e.getMessage();
        }
        return null;
    }

    /**
     * Continues the cut-short run {@code history} (already shown or not) with {@code threads}
     * threads, as {@code evolve --resume} does; the caller has asked the user.
     */
    void continueRun(RunHistory history, int threads) {
        if (busy()) {
            problem("Cannot continue", "a run is going; stop it first");
            return;
        }
        if (history.complete()) {
            problem("Nothing to continue", history.completeText());
            return;
        }
        try {
            // Claimed and let go at once, so that a folder another process writes changes nothing here;
            // the run claims it again for as long as it writes.
            RunClaim.take(history.point().folder()).close();
        } catch (RunClaim.Busy e) {
            problem("Cannot continue", e.getMessage());
            return;
        } catch (IOException e) {
            problem("Cannot continue", "cannot write the run folder: " + e.getMessage());
            return;
        }
        start = null;
        fire(Change.START_POPULATION);
        show(history.config(), history.directory(), history.generations());
        showFirstGeneration = history.generations().isEmpty();
        RecordingLife lives = keptLives(history.config());
        EvolutionRun run = lives == null ? EvolutionRun.resuming(history.point(), threads)
                : EvolutionRun.resuming(history.point(), threads, lives);
        begin(new EvolutionWorker(run, history.point(), lives, this),
                "Continuing " + history.directory() + " at generation " + history.point().nextGeneration()
                        + " of 0.." + (history.config().generations() - 1) + " ...");
        followNewestIfIdle(true);
    }

    /**
     * Shows the run in {@code history} without writing anything: its whole history, replayable;
     * while another process writes it, new generations as they appear.
     */
    void open(RunHistory history) {
        if (busy()) {
            problem("Cannot open", "a run is going; stop it first");
            return;
        }
        show(history.config(), history.directory(), history.generations());
        if (history.beingWritten()) {
            setState(RunState.WATCHED);
            watcher = new RunWatcher(history, this);
            watcher.start();
            setMessage("Watching " + history.directory() + ": another process is writing it; new generations"
                    + " appear as they are written. Nothing is written here.");
        } else {
            setMessage("Opened " + history.directory() + ": " + history.describe() + ".");
        }
        fire(Change.RUN_STATE);
        followNewestIfIdle(true);
    }

    /**
     * A life that keeps a generation's worms as they are evaluated, so the newest generation
     * replays without being simulated again; null if a generation of them would take too much
     * memory. It keeps them only when they will soon be shown ({@link #keepLivesIfSoonShown}).
     */
    private RecordingLife keptLives(RunConfig config) {
        keptLives = RecordingLife.worthIt(config.blueprint(), config.lifespan(), config.ga().populationSize())
                ? new RecordingLife(config.physics(), config.blueprint(), config.lifespan())
                : null;
        keepLivesIfSoonShown();
        return keptLives;
    }

    /**
     * Keeps the running evolution's lives only while the whole generation is shown and the
     * replay, following the newest generation, will end within about {@link
     * #GENERATIONS_KEPT_AHEAD} generations' time: then the generation it turns to next is kept
     * as it is evaluated. Keeping every generation cost evolution 1 to 4 per cent of its rate
     * (docs/performance.md), though at 1x a replay lasts as long as dozens of generations take
     * to evolve and shows only one of them. A worm whose life was not kept (the generation came
     * sooner or later than foreseen) is simulated again for its replay, at the cost of one
     * evaluation.
     */
    private void keepLivesIfSoonShown() {
        if (keptLives == null) {
            return;
        }
        boolean soon = evaluationsPerSecond <= 0
                || player.secondsLeft() <= GENERATIONS_KEPT_AHEAD * evaluations / evaluationsPerSecond;
        keptLives.keep(shown.contains(View.WHOLE_GENERATION) && followNewest && soon);
    }

    private void show(RunConfig config, Path directory, List<Generation> history) {
        stopWatching();
        newestLives = List.of();
        newestLivesGeneration = -1;
        runConfig = config;
        runDirectory = directory;
        generations.clear();
        bestSoFar = null;
        running = -1;
        evaluationsPerSecond = 0;
        history.forEach(this::remember);
        fire(Change.HISTORY);
    }

    /**
     * While a run evolves here, the replay shows 24 frames a second instead of 60: on two
     * cores, the window's drawing takes its time from evolution (docs/performance.md).
     */
    private void setState(RunState next) {
        state = next;
        player.setRunRate(next == RunState.EVOLVING);
    }

    private void begin(EvolutionWorker next, String text) {
        worker = next;
        lastWorker = next;
        setState(RunState.EVOLVING);
        message = text;
        fire(Change.RUN_STATE);
        fire(Change.STATUS);
        worker.start();
    }

    /** Adds a finished generation and keeps the best so far: the first to reach the top fitness. */
    private void remember(Generation generation) {
        generations.add(generation);
        Individual best = generation.best();
        if (bestSoFar == null || best.fitness() > bestSoFar.fitness()) {
            bestSoFar = best;
            bestSoFarGeneration = generation.number();
        }
    }

    private void add(Generation generation) {
        remember(generation);
        fire(Change.GENERATION_ADDED);
        boolean idle = player.track() == null || player.atEnd() || showFirstGeneration;
        showFirstGeneration = false;
        followNewestIfIdle(idle);
    }

    /** Replays the newest generation's best if following, {@code idle} and the pointer is elsewhere. */
    private void followNewestIfIdle(boolean idle) {
        if (followNewest && !held && idle && !generations.isEmpty()) {
            Generation newest = generations.get(generations.size() - 1);
            if (replayed == null || replayed.generation() != newest.number()) {
                replayGeneration(newest.number());
            }
        }
    }

    void togglePause() {
        if (worker == null) {
            return;
        }
        boolean nowPaused = !worker.paused();
        worker.setPaused(nowPaused);
        setState(nowPaused ? RunState.PAUSED : RunState.EVOLVING);
        fire(Change.RUN_STATE);
        fire(Change.STATUS);
    }

    /** Stops a run evolving here (the generation in progress is abandoned), or stops watching one. */
    void stop() {
        if (worker != null) {
            worker.stop();
        } else if (watcher != null) {
            stopWatching();
            setMessage("Stopped watching " + runDirectory + ".");
            fire(Change.RUN_STATE);
        }
    }

    private void stopWatching() {
        if (watcher != null) {
            watcher.stop();
            watcher = null;
            setState(RunState.AT_REST);
        }
    }

    @Override
    public void generationStarted(int number, int count) {
        running = number;
        evaluated = 0;
        evaluations = count;
        fire(Change.PROGRESS);
        fire(Change.STATUS);
    }

    @Override
    public void evaluated(int done) {
        evaluated = done;
        fire(Change.PROGRESS);
    }

    @Override
    public void generationDone(Generation generation, double rate, List<ReplayTrack> lives) {
        newestLives = lives;
        newestLivesGeneration = generation.number();
        evaluated = evaluations;
        evaluationsPerSecond = rate;
        add(generation);
        keepLivesIfSoonShown();
        fire(Change.PROGRESS);
        fire(Change.STATUS);
    }

    @Override
    public void ended(Generation last, boolean stopped, String runProblem) {
        worker = null;
        running = -1;
        setState(RunState.AT_REST);
        String where = " Files: " + runDirectory;
        if (runProblem != null) {
            message = "Run failed: " + runProblem + "." + where;
        } else {
            message = (stopped ? "Stopped after " + generations.size() + " generations."
                    : "Done: " + generations.size() + " generations.") + bestText() + where;
        }
        fire(Change.RUN_STATE);
        fire(Change.PROGRESS);
        fire(Change.STATUS);
        for (Listener listener : List.copyOf(listeners)) {
            listener.runEnded(last, runProblem);
        }
    }

    @Override
    public void appeared(List<Generation> added) {
        if (watcher == null) {
            return;
        }
        for (Generation generation : added) {
            add(generation);
        }
        fire(Change.STATUS);
    }

    @Override
    public void writerGone(RunHistory last, String how) {
        if (watcher == null) {
            return;
        }
        watcher = null;
        setState(RunState.AT_REST);
        setMessage("The process writing " + runDirectory + " " + how + ": " + last.describe() + ".");
        fire(Change.RUN_STATE);
    }

    // ---- the replay -------------------------------------------------------------------------

    /** The user chose generation {@code number}: replay its best, and stop following the newest. */
    void chooseGeneration(int number) {
        setFollowNewest(false);
        replayGeneration(number);
    }

    /** The user chose {@code chosen} (say from a file): replay it, and stop following the newest. */
    void replayChosen(Replayable chosen, String text) {
        setFollowNewest(false);
        replay(chosen);
        if (replayed == chosen) {
            setMessage(text);
        }
    }

    /** Replays the previous ({@code delta} −1) or next (+1) generation's best. */
    void stepGeneration(int delta) {
        if (generations.isEmpty()) {
            return;
        }
        int first = generations.get(0).number();
        int newest = generations.get(generations.size() - 1).number();
        int current = replayed != null && replayed.generation() >= 0 ? replayed.generation() : newest;
        chooseGeneration(Math.max(first, Math.min(current + delta, newest)));
    }

    void replayGeneration(int number) {
        generation(number).ifPresent(generation -> {
            Individual best = generation.best();
            replay(new Replayable("generation " + number + ", best", number, best.genome(), best.fitness(),
                    runConfig));
        });
    }

    /** Replays {@code next} from its start. */
    void replay(Replayable next) {
        if (!next.replayable()) {
            problem("Cannot replay", "a life span of " + next.config().lifespan()
                    + " steps is too long to replay; at most " + ReplayTrack.MAX_STEPS);
            return;
        }
        replayed = next;
        ReplayTrack kept = keptLife(next);
        player.play(kept != null ? kept : next.track(), companionsOf(next));
        keepLivesIfSoonShown();
        fire(Change.REPLAYED);
        if (!busy() && (message == null || message.startsWith(REPLAYING))) {
            // Never a stale "Replaying ..." about what was replayed before.
            setMessage(REPLAYING + next.caption() + ".");
        }
    }

    /** With the whole generation shown, the replays of its other worms; else none. */
    private List<ReplayTrack> companionsOf(Replayable next) {
        if (!shown.contains(View.WHOLE_GENERATION) || next.generation() < 0 || next.config() != runConfig) {
            return List.of();
        }
        Optional<Generation> generation = generation(next.generation());
        if (generation.isEmpty()) {
            return List.of();
        }
        List<Individual> individuals = generation.get().individuals();
        int best = generation.get().bestIndex();
        List<ReplayTrack> tracks = new ArrayList<>(individuals.size() - 1);
        for (int i = 0; i < individuals.size(); i++) {
            if (i != best) {
                Individual other = individuals.get(i);
                ReplayTrack kept = keptLife(next.generation(), i);
                tracks.add(kept != null ? kept : new ReplayTrack("", other.genome(), runConfig.physics(),
                        runConfig.blueprint(), runConfig.lifespan(), other.fitness()));
            }
        }
        return tracks;
    }

    /** {@code next}'s life as the running evolution simulated it, if it is of the newest generation and kept; else null. */
    private ReplayTrack keptLife(Replayable next) {
        if (next.config() != runConfig || next.generation() != newestLivesGeneration) {
            return null;
        }
        for (ReplayTrack kept : newestLives) {
            if (kept != null && kept.genome().equals(next.genome())) {
                return kept.as(next.caption(), next.recordedFitness());
            }
        }
        return null;
    }

    /** Individual {@code index}'s kept life in generation {@code number}, or null. */
    private ReplayTrack keptLife(int number, int index) {
        return number == newestLivesGeneration && index < newestLives.size() ? newestLives.get(index) : null;
    }

    /** Shows or hides an optional view; showing the whole generation replays the current one with it. */
    void setShown(View view, boolean show) {
        boolean changed = show ? shown.add(view) : shown.remove(view);
        if (changed) {
            keepLivesIfSoonShown();
            fire(Change.VIEWS);
            if (view == View.WHOLE_GENERATION && replayed != null && replayed.generation() >= 0) {
                replay(replayed);
            }
        }
    }

    boolean shows(View view) {
        return shown.contains(view);
    }

    private void replayEnded() {
        followNewestIfIdle(true);
    }

    void setFollowNewest(boolean follow) {
        if (follow != followNewest) {
            followNewest = follow;
            fire(Change.FOLLOW);
            followNewestIfIdle(player.track() == null || player.atEnd());
            keepLivesIfSoonShown();
        }
    }

    /**
     * Whether the pointer is over the generation list or the chart: while it is, following the
     * newest generation never changes what is replayed or highlighted, so nothing moves under it.
     */
    void setHeld(boolean pointerOver) {
        if (pointerOver != held) {
            held = pointerOver;
            if (!held) {
                followNewestIfIdle(player.track() == null || player.atEnd());
            }
        }
    }

    // ---- the next run's start ---------------------------------------------------------------

    void chooseStartPopulation(StartPopulation population) {
        if (busy()) {
            problem("Cannot change the start", "a run is going; stop it first");
            return;
        }
        start = population;
        fire(Change.START_POPULATION);
        setMessage("The next run starts from " + population.file() + " (" + population.genomes().size()
                + " individuals). Press F5 to start.");
    }

    Optional<StartPopulation> startPopulation() {
        return Optional.ofNullable(start);
    }

    // ---- what views read --------------------------------------------------------------------

    /** The generations of the run shown, oldest first; unmodifiable, and live. */
    List<Generation> generations() {
        return Collections.unmodifiableList(generations);
    }

    Optional<Generation> generation(int number) {
        int index = indexOf(number);
        return index < 0 ? Optional.empty() : Optional.of(generations.get(index));
    }

    /** The position of generation {@code number} in {@link #generations()}, or -1. */
    int indexOf(int number) {
        if (!generations.isEmpty()) {
            int index = number - generations.get(0).number();
            if (index >= 0 && index < generations.size() && generations.get(index).number() == number) {
                return index;
            }
        }
        return -1;
    }

    RunState state() {
        return state;
    }

    /** Whether a run evolves here or is watched: then no other may start. */
    boolean busy() {
        return worker != null || watcher != null;
    }

    boolean evolving() {
        return worker != null;
    }

    RunConfig runConfig() {
        return runConfig;
    }

    Path runDirectory() {
        return runDirectory;
    }

    /** What is replayed now, or null. */
    Replayable replayed() {
        return replayed;
    }

    ReplayPlayer player() {
        return player;
    }

    boolean followsNewest() {
        return followNewest;
    }

    /** The fittest genome of the run shown so far, or null before its first generation. */
    Replayable bestSoFar() {
        return bestSoFar == null ? null : new Replayable("best so far (generation " + bestSoFarGeneration + ")",
                bestSoFarGeneration, bestSoFar.genome(), bestSoFar.fitness(), runConfig);
    }

    /** The generation running now, or -1. */
    int runningGeneration() {
        return running;
    }

    /** Creatures evaluated so far in the running generation, and how many it evaluates. */
    int evaluated() {
        return evaluated;
    }

    int evaluations() {
        return evaluations;
    }

    /** Waits until the latest run's thread has ended; call from any thread but the EDT, after a stop. */
    void awaitRunEnd() throws InterruptedException {
        EvolutionWorker latest = lastWorker;
        if (latest != null) {
            latest.awaitEnd();
        }
    }

    /** Sets the message the status line shows when no run is evolving. */
    void setMessage(String text) {
        message = text;
        fire(Change.STATUS);
    }

    /** The status line: the running generation while evolving, else the latest message. */
    String status() {
        if (worker == null || running < 0) {
            return message != null ? message : status;
        }
        StringBuilder text = new StringBuilder();
        int total = runConfig.generations();
        if (worker.paused()) {
            text.append(generations.size() > 0 && generations.get(generations.size() - 1).number() == running
                    ? "Paused after generation " + running + "." : "Pausing after generation " + running + ".");
        } else {
            text.append("Generation ").append(running).append(" (").append(running + 1).append(" of ")
                    .append(total).append(").");
        }
        if (evaluationsPerSecond > 0) {
            text.append(String.format(Locale.ROOT, " %.1f evaluations/s.", evaluationsPerSecond));
        }
        text.append(bestText());
        return text.toString();
    }

    private String bestText() {
        return bestSoFar == null ? "" : String.format(Locale.ROOT, " Best so far %.2f px, first reached in"
                + " generation %d.", bestSoFar.fitness(), bestSoFarGeneration);
    }

    /** Stops the replay, the watcher and any run. */
    void dispose() {
        stop();
        stopWatching();
        player.dispose();
    }
}
