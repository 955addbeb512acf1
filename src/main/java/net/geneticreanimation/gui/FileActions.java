package net.geneticreanimation.gui;

import java.awt.Component;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.function.Consumer;
import javax.swing.Action;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.filechooser.FileNameExtensionFilter;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.io.SettingsFile;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * The window's file actions: open a genome to replay, open a run folder, continue a run cut
 * short, evolve from a population file, save the replayed genome or the run's best so far,
 * and, through {@link PictureActions}, export the chart and record the replay as a GIF. Each reads what the user chose completely and
 * checks it before it calls the {@link ViewerModel}, so a bad file gets a dialog naming the
 * file, line and problem and changes nothing. Nothing is written without the user choosing
 * where, and nothing is overwritten without asking ({@link FileDialogs}). Actions with nothing
 * to act on are disabled. Reading a run folder and recording a GIF run on threads of their own.
 *
 * <p>Confined to the Event Dispatch Thread, apart from those threads.
 */
final class FileActions {
    private static final int CTRL = InputEvent.CTRL_DOWN_MASK;
    private static final int SHIFT = InputEvent.SHIFT_DOWN_MASK;
    private static final FileNameExtensionFilter TEXT = new FileNameExtensionFilter("Genome and population files (*.txt)", "txt");
    /** What Open genome offers: genome and population files, and creature cards (docs/cards.md). */
    private static final FileNameExtensionFilter GENOMES = new FileNameExtensionFilter(
            "Genomes, populations and creature cards (*.txt, *.creature)", "txt", "creature");

    /** The settings fields, which may hold bad values. */
    interface Fields {
        int threads() throws InvalidSettingException;

        /** The settings the fields describe: they say how long a population's genomes must be. */
        RunConfig config() throws InvalidSettingException;
    }

    private final ViewerModel model;
    private final FileDialogs dialogs;
    private final Fields fields;
    private final FitnessChart chart;
    private final String version;
    private final ExecutorService background = Executors.newSingleThreadExecutor(task -> {
        Thread thread = new Thread(task, "file-worker");
        thread.setDaemon(true);
        return thread;
    });
    private final Action openGenome;
    private final Action openRun;
    private final Action continueRun;
    private final Action evolveFrom;
    private final Action saveGenome;
    private final Action saveBest;
    private final Action exportChart;
    private final Action recordGif;

    FileActions(ViewerModel model, Component parent, Fields fields, FitnessChart chart, String version) {
        this.model = model;
        this.dialogs = new FileDialogs(parent);
        this.fields = fields;
        this.chart = chart;
        this.version = version;
        openGenome = Shortcuts.action("Open genome...", KeyStroke.getKeyStroke(KeyEvent.VK_O, CTRL), e -> replayFromFile(),
                "Show a genome, or the fittest of a population file, with its own settings (Ctrl+O)");
        openRun = Shortcuts.action("Open run...", KeyStroke.getKeyStroke(KeyEvent.VK_R, CTRL), e -> chooseRun(false),
                "Show a run folder's whole history, complete, cut short or being written; writes nothing (Ctrl+R)");
        continueRun = Shortcuts.action("Continue run...", KeyStroke.getKeyStroke(KeyEvent.VK_R, CTRL | SHIFT),
                e -> chooseRun(true), "Continue a run that was cut short (the one shown, if it was), after asking"
                        + " (Ctrl+Shift+R)");
        evolveFrom = Shortcuts.action("Evolve from population...", KeyStroke.getKeyStroke(KeyEvent.VK_O, CTRL | SHIFT),
                e -> chooseStartPopulation(), "Start the next run from a saved population (Ctrl+Shift+O)");
        saveGenome = Shortcuts.action("Save genome...", KeyStroke.getKeyStroke(KeyEvent.VK_S, CTRL),
                e -> save(model.replayed(), "the replayed genome"),
                "Save the replayed genome with its settings (Ctrl+S)");
        saveBest = Shortcuts.action("Save best so far...", KeyStroke.getKeyStroke(KeyEvent.VK_S, CTRL | SHIFT),
                e -> save(model.bestSoFar(), "the run's best genome so far"),
                "Save the run's fittest genome so far with its settings (Ctrl+Shift+S)");
        PictureActions pictures = new PictureActions(model, dialogs, chart, background);
        exportChart = Shortcuts.action("Export chart...", KeyStroke.getKeyStroke(KeyEvent.VK_E, CTRL),
                e -> pictures.exportChart(), "Save the fitness chart as a PNG (Ctrl+E)");
        recordGif = Shortcuts.action("Record GIF...", KeyStroke.getKeyStroke(KeyEvent.VK_G, CTRL),
                e -> pictures.recordGif(), "Record the replay as an animated GIF (Ctrl+G)");
        // What is replayed, the run's generations and whether it goes: all the actions depend on.
        model.addListener(new ModelListener() {
            @Override
            public void replayedChanged() {
                updateEnabled();
            }

            @Override
            public void historyShown() {
                updateEnabled();
            }

            @Override
            public void generationAdded(Generation generation) {
                updateEnabled();
            }

            @Override
            public void runStateChanged() {
                updateEnabled();
            }
        });
        updateEnabled();
    }

    /** Only what has something to act on is enabled: never an action that would answer with an error. */
    private void updateEnabled() {
        boolean replaying = model.replayed() != null;
        saveGenome.setEnabled(replaying);
        recordGif.setEnabled(replaying);
        saveBest.setEnabled(model.bestSoFar() != null);
        exportChart.setEnabled(!model.generations().isEmpty());
        boolean free = !model.busy();
        // Open genome shows the genome in place of the run shown: not while that run goes.
        openGenome.setEnabled(free);
        openRun.setEnabled(free);
        continueRun.setEnabled(free);
        evolveFrom.setEnabled(free);
    }

    /** File menu order; null stands for a separator. */
    List<Action> menu() {
        return java.util.Arrays.asList(openGenome, openRun, continueRun, evolveFrom, null, saveGenome, saveBest,
                exportChart, recordGif);
    }

    /** The tool bar's file buttons. */
    List<Action> toolBar() {
        return List.of(openGenome, openRun, saveGenome, recordGif);
    }

    private void showProblem(String title, String message) {
        dialogs.problem(title, message);
    }

    private void replayFromFile() {
        Optional<Path> file = dialogs.open("Open a genome or population file", GENOMES);
        if (file.isEmpty()) {
            return;
        }
        try {
            SavedGenome saved = SavedGenome.load(file.get(), Optional.empty(), Optional.empty());
            model.openGenome(Replayable.of(saved), MainWindow.replayingText(saved));
        } catch (InputFileException e) {
            showProblem("Cannot open", Problems.forPerson(e));
        } catch (InvalidSettingException e) {
            showProblem("Cannot open", e.getMessage());
        }
    }

    private void chooseStartPopulation() {
        Optional<Path> file = dialogs.open("Evolve from a population file", TEXT);
        if (file.isEmpty()) {
            return;
        }
        try {
            // Read once, and its bytes kept as they are for the run folder's copy.
            PopulationFile.Contents contents = PopulationFile.readKeepingBytes(file.get(), fields.config());
            List<PopulationFile.Entry> entries = contents.entries();
            if (entries.size() < 2) {
                throw new InputFileException(file.get(), 0, "holds " + entries.size()
                        + " individual; a population needs at least 2");
            }
            model.chooseStartPopulation(new StartPopulation(file.get(),
                    entries.stream().map(PopulationFile.Entry::genome).toList(), contents.bytes()));
        } catch (InputFileException e) {
            showProblem("Cannot open", Problems.forPerson(e));
        } catch (InvalidSettingException e) {
            showProblem("Cannot open", e.getMessage());
        }
    }

    /**
     * Chooses a run folder and shows it; to continue it, asks first. Continue takes up the run
     * shown if it was cut short, without asking for its folder again.
     */
    private void chooseRun(boolean toContinue) {
        Optional<Path> shown = toContinue ? model.continuableFolder() : Optional.empty();
        Optional<Path> directory = shown.isPresent() ? shown
                : dialogs.folder(toContinue ? "Continue a run cut short" : "Open a run folder");
        directory.ifPresent(d -> readRun(d, history -> {
            if (toContinue) {
                continueAfterAsking(history);
            } else {
                model.open(history);
            }
        }));
    }

    /**
     * The saved genome in {@code directory} if it holds one and no whole run: a {@code best.txt}
     * and no generation files, as each folder of {@code recordings/} does; else empty.
     */
    static Optional<Path> recordingIn(Path directory) {
        Path best = directory.resolve("best.txt");
        if (!java.nio.file.Files.isRegularFile(best)
                || java.nio.file.Files.exists(directory.resolve(net.geneticreanimation.io.RunFolder.generationFileName(0)))) {
            return Optional.empty();
        }
        return Optional.of(best);
    }

    /**
     * Reads {@code directory} off the Event Dispatch Thread, then hands it to {@code then} there;
     * a folder that holds a saved genome and no whole run opens that genome as Open genome does.
     */
    void readRun(Path directory, Consumer<RunHistory> then) {
        openRun.setEnabled(false);
        continueRun.setEnabled(false);
        model.setMessage("Reading " + directory + " ...");
        // A long run takes seconds to read; the window stays responsive meanwhile.
        background.submit(() -> {
            Runnable next;
            try {
                Optional<Path> recording = recordingIn(directory);
                if (recording.isPresent()) {
                    SavedGenome saved = SavedGenome.load(recording.get(), Optional.empty(), Optional.empty());
                    next = () -> model.openGenome(Replayable.of(saved), directory + " holds a saved genome, not a whole"
                            + " run: replaying " + saved.file() + " (settings: " + saved.settingsSource() + ").");
                } else {
                    RunHistory history = RunHistory.read(directory);
                    next = () -> then.accept(history);
                }
            } catch (InputFileException | InvalidSettingException e) {
                next = () -> {
                    model.setMessage("Cannot open " + directory + ".");
                    showProblem("Cannot open the run", e instanceof InputFileException input
                            ? Problems.forPerson(input) : e.getMessage());
                };
            }
            Runnable shown = next;
            SwingUtilities.invokeLater(() -> {
                updateEnabled();
                shown.run();
            });
        });
    }

    /** Continues {@code history} once the user has agreed to what will be written where. */
    void continueAfterAsking(RunHistory history) {
        String why = history.whyNotContinuable();
        if (why != null) {
            model.open(history);
            if (!history.beingWritten()) {
                dialogs.note("Nothing to continue", why + ". It is shown read-only.");
            }
            return;
        }
        int threadCount;
        try {
            threadCount = fields.threads();
        } catch (InvalidSettingException e) {
            showProblem("Cannot continue", e.getMessage());
            return;
        }
        if (dialogs.confirm("Continue this run?", history.continueQuestion(), "Continue", "Cancel")) {
            model.continueRun(history, threadCount);
        } else {
            model.open(history);
        }
    }

    /**
     * Saves {@code replayable} as a genome file (a population file of one) with its settings
     * in a file of its own beside it, asking before either replaces a file.
     */
    private void save(Replayable replayable, String what) {
        if (replayable == null) {
            return;
        }
        Optional<Score> score = recordedScore(replayable);
        if (score.isEmpty()) {
            dialogs.note("Not yet", "the genome has no recorded fitness and its replay is still being simulated;"
                    + " save it once the replay has ended");
            return;
        }
        Optional<Path> chosen = dialogs.save("Save " + what, TEXT, ".txt", SavedGenome::ownSettings,
                PictureActions.gifName(replayable).replaceAll("\\.gif$", ".txt"), null);
        if (chosen.isEmpty()) {
            return;
        }
        Path file = chosen.get();
        Path settings = SavedGenome.ownSettings(file);
        try {
            OutputFiles.check("", file, List.of());
            OutputFiles.check("", settings, List.of());
            AtomicFiles.write(settings, SettingsFile.format(replayable.config(), version));
            PopulationFile.write(file, List.of(new Individual(replayable.genome(), score.get())),
                    replayable.config().blueprint().bodyGenes(), replayable.config().physics().task());
            model.setMessage("Saved " + file + " and its settings " + settings.getFileName() + ".");
        } catch (OutputFiles.Refused e) {
            showProblem("Cannot save", e.getMessage());
        } catch (IOException e) {
            showProblem("Cannot save", file + ": " + e.getMessage());
        }
    }

    /** The fitness to record: the recorded one, or the replay's own once it is complete. */
    private Optional<Score> recordedScore(Replayable replayable) {
        if (!Double.isNaN(replayable.recordedFitness())) {
            return Optional.of(Score.fromRecorded(replayable.recordedFitness()));
        }
        ReplayTrack track = model.player().track();
        return track != null && replayable == model.replayed() && track.complete()
                ? Optional.of(track.finalScore()) : Optional.empty();
    }

    void dispose() {
        background.shutdownNow();
    }
}
