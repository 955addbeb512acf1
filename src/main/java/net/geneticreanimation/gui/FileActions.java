package net.geneticreanimation.gui;

import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.io.File;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import javax.swing.Action;
import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.filechooser.FileNameExtensionFilter;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.io.SettingValues;
import net.geneticreanimation.io.SettingsFile;

/**
 * The window's file actions: open a genome to replay, evolve from a population file, resume a
 * saved run, save the replayed genome or the run's best so far, export the chart, record the replay as a GIF. A file the user gives is
 * read completely and checked before anything changes, so a bad one gets a dialog naming the
 * file, line and problem and leaves the current run and its files alone. Recording a GIF
 * simulates and encodes on a thread of its own.
 *
 * <p>Confined to the Event Dispatch Thread, apart from the recording thread it owns and the
 * thread that reads a run to resume.
 */
final class FileActions {
    private static final int CTRL = InputEvent.CTRL_DOWN_MASK;
    private static final FileNameExtensionFilter TEXT = new FileNameExtensionFilter("Genome and population files (*.txt)", "txt");

    private final MainWindow window;
    private final String version;
    private final ExecutorService recorder = Executors.newSingleThreadExecutor(task -> {
        Thread thread = new Thread(task, "gif-recorder");
        thread.setDaemon(true);
        return thread;
    });
    private final Action openGenome;
    private final Action evolveFrom;
    private final Action resumeRun;
    private final Action saveGenome;
    private final Action saveBest;
    private final Action exportChart;
    private final Action recordGif;
    private File lastFolder = Path.of("").toAbsolutePath().toFile();
    private List<Genome> startPopulation;
    private String startText;

    FileActions(MainWindow window, String version) {
        this.window = window;
        this.version = version;
        openGenome = Shortcuts.action("Open genome...", KeyStroke.getKeyStroke(KeyEvent.VK_O, CTRL), e -> replayFromFile());
        evolveFrom = Shortcuts.action("Evolve from population...",
                KeyStroke.getKeyStroke(KeyEvent.VK_O, CTRL | InputEvent.SHIFT_DOWN_MASK), e -> chooseStartPopulation());
        resumeRun = Shortcuts.action("Resume run...", KeyStroke.getKeyStroke(KeyEvent.VK_R, CTRL), e -> chooseRunToResume());
        saveGenome = Shortcuts.action("Save genome...", KeyStroke.getKeyStroke(KeyEvent.VK_S, CTRL), e -> saveReplayedGenome());
        saveBest = Shortcuts.action("Save best so far...",
                KeyStroke.getKeyStroke(KeyEvent.VK_S, CTRL | InputEvent.SHIFT_DOWN_MASK), e -> saveBestSoFar());
        exportChart = Shortcuts.action("Export chart...", KeyStroke.getKeyStroke(KeyEvent.VK_E, CTRL), e -> exportChartPng());
        recordGif = Shortcuts.action("Record GIF...", KeyStroke.getKeyStroke(KeyEvent.VK_G, CTRL), e -> recordReplayGif());
        openGenome.putValue(Action.SHORT_DESCRIPTION, "Replay a genome or the fittest of a population file (Ctrl+O)");
        evolveFrom.putValue(Action.SHORT_DESCRIPTION, "Start the next run from a saved population (Ctrl+Shift+O)");
        resumeRun.putValue(Action.SHORT_DESCRIPTION, "Continue a run folder from its last complete generation (Ctrl+R)");
        saveGenome.putValue(Action.SHORT_DESCRIPTION, "Save the replayed genome as a genome file (Ctrl+S)");
        saveBest.putValue(Action.SHORT_DESCRIPTION, "Save the run's fittest genome so far (Ctrl+Shift+S)");
        exportChart.putValue(Action.SHORT_DESCRIPTION, "Save the fitness chart as a PNG (Ctrl+E)");
        recordGif.putValue(Action.SHORT_DESCRIPTION, "Record the replayed worm as an animated GIF (Ctrl+G)");
    }

    Action openGenome() {
        return openGenome;
    }

    Action evolveFrom() {
        return evolveFrom;
    }

    Action resumeRun() {
        return resumeRun;
    }

    Action saveGenome() {
        return saveGenome;
    }

    Action saveBest() {
        return saveBest;
    }

    Action exportChart() {
        return exportChart;
    }

    Action recordGif() {
        return recordGif;
    }

    void showProblem(String title, String message) {
        JOptionPane.showMessageDialog(window, message, title, JOptionPane.ERROR_MESSAGE);
    }

    private void replayFromFile() {
        Optional<Path> file = choose("Open a genome or population file", false, TEXT);
        if (file.isEmpty()) {
            return;
        }
        try {
            SavedGenome saved = SavedGenome.load(file.get(), Optional.empty(), Optional.empty());
            window.replayChosen(Replayable.of(saved));
            window.setStatus("Replaying " + saved.file() + " #" + saved.index() + " (settings: "
                    + saved.settingsSource() + ")");
        } catch (InputFileException | InvalidSettingException e) {
            showProblem("Cannot open", e.getMessage());
        }
    }

    private void chooseStartPopulation() {
        if (window.running()) {
            showProblem("Cannot change the start", "a run is going; stop it first");
            return;
        }
        Optional<Path> file = choose("Evolve from a population file", false, TEXT);
        if (file.isEmpty()) {
            return;
        }
        try {
            List<PopulationFile.Entry> entries = PopulationFile.read(file.get(), window.settings().config());
            if (entries.size() < 2) {
                throw new InputFileException(file.get(), 0, "holds " + entries.size()
                        + " individual; a population needs at least 2");
            }
            String text = Files.readString(file.get(), StandardCharsets.ISO_8859_1);
            startPopulation = entries.stream().map(PopulationFile.Entry::genome).toList();
            startText = text;
            window.settings().fixPopulation(entries.size());
            window.setStatus("The next run starts from " + file.get() + " (" + entries.size()
                    + " individuals). Press F5 to start.");
        } catch (InputFileException | InvalidSettingException e) {
            showProblem("Cannot open", e.getMessage());
        } catch (IOException e) {
            showProblem("Cannot open", file.get() + ": cannot read: " + e.getMessage());
        }
    }

    private void chooseRunToResume() {
        if (window.running()) {
            showProblem("Cannot resume", "a run is going; stop it first");
            return;
        }
        JFileChooser chooser = new JFileChooser(lastFolder);
        chooser.setDialogTitle("Resume a run folder");
        chooser.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        if (chooser.showOpenDialog(window) != JFileChooser.APPROVE_OPTION) {
            return;
        }
        lastFolder = chooser.getCurrentDirectory();
        Path directory = chooser.getSelectedFile().toPath();
        resumeRun.setEnabled(false);
        window.setStatus("Reading " + directory + " ...");
        // A long run takes seconds to read; the window stays responsive meanwhile.
        Thread reader = new Thread(() -> {
            Runnable then;
            try {
                ResumedRun saved = ResumedRun.read(directory);
                then = () -> window.resume(saved);
            } catch (InputFileException | InvalidSettingException e) {
                then = () -> {
                    window.setStatus("Cannot resume " + directory + ".");
                    showProblem("Cannot resume", e.getMessage());
                };
            }
            Runnable next = then;
            SwingUtilities.invokeLater(() -> {
                resumeRun.setEnabled(true);
                next.run();
            });
        }, "run-reader");
        reader.setDaemon(true);
        reader.start();
    }

    /** Drops a starting population chosen for the next run: a resumed run has its own. */
    void forgetStartPopulation() {
        startPopulation = null;
        startText = null;
    }

    /** The starting population chosen for the next run (null: random), which the run takes. */
    List<Genome> takeStartPopulation() {
        List<Genome> population = startPopulation;
        startPopulation = null;
        return population;
    }

    /**
     * Why the starting population chosen cannot start a run of {@code config}, if so: its
     * genomes are of another length than the body and brain settings give.
     */
    Optional<String> startPopulationMisfit(RunConfig config) {
        if (startPopulation == null || startPopulation.get(0).length() == config.genomeLength()) {
            return Optional.empty();
        }
        return Optional.of("the starting population's genomes have " + startPopulation.get(0).length()
                + " weights, but the settings need " + config.genomeLength() + " (" + config.brainSettings() + ")");
    }

    /** Creates the run folder and, if the run starts from a file, records that population in it. */
    RunFolder createRunFolder(Path directory, RunConfig config) throws IOException {
        RunFolder folder = RunFolder.create(directory, config, version, startPopulation != null ? startText : null);
        startText = null;
        return folder;
    }

    private void saveReplayedGenome() {
        save(window.replayed(), "the replayed genome", "no genome is replayed yet");
    }

    private void saveBestSoFar() {
        save(window.bestSoFar(), "the run's best genome so far", "no generation has finished yet");
    }

    /** Saves {@code replayed} as a genome file, with its settings beside it where the folder has none. */
    private void save(Replayable replayed, String what, String whyNothing) {
        if (replayed == null) {
            showProblem("Nothing to save", whyNothing);
            return;
        }
        Optional<Path> chosen = choose("Save " + what, true, TEXT);
        if (chosen.isEmpty()) {
            return;
        }
        Path file = withExtension(chosen.get(), ".txt");
        Optional<Score> score = recordedScore(replayed);
        if (score.isEmpty()) {
            showProblem("Cannot save yet", "the genome has no recorded fitness and its replay is still being simulated");
            return;
        }
        try {
            PopulationFile.write(file, List.of(new Individual(replayed.genome(), score.get())));
            Path settings = SavedGenome.besideSettings(file);
            String wanted = SettingsFile.format(replayed.config(), version);
            String note = "";
            if (!Files.exists(settings)) {
                AtomicFiles.write(settings, wanted);
                note = " and its settings to " + settings;
            } else if (!sameSettings(settings, replayed.config())) {
                note = ". Note: " + settings + " holds other settings, which a replay of this file will use";
            }
            window.setStatus("Saved " + file + note);
        } catch (IOException e) {
            showProblem("Cannot save", file + ": " + e.getMessage());
        }
    }

    private static boolean sameSettings(Path file, RunConfig config) {
        try {
            return RunConfig.layered(SettingsFile.defaults().overriddenBy(SettingsFile.readRun(file)), List.of(),
                    SettingValues.empty()).equals(config);
        } catch (InputFileException | InvalidSettingException e) {
            return false;
        }
    }

    /** The fitness to record: the recorded one, or the replay's own once it is complete. */
    private Optional<Score> recordedScore(Replayable replayed) {
        if (!Double.isNaN(replayed.recordedFitness())) {
            return Optional.of(Score.fromRecorded(replayed.recordedFitness()));
        }
        ReplayTrack track = window.replayedTrack();
        return track != null && track.complete() ? Optional.of(track.finalScore()) : Optional.empty();
    }

    private void exportChartPng() {
        Optional<Path> chosen = choose("Export the fitness chart", true,
                new FileNameExtensionFilter("PNG images (*.png)", "png"));
        if (chosen.isEmpty()) {
            return;
        }
        Path file = withExtension(chosen.get(), ".png");
        try {
            window.chart().writePng(file, 1000, 500);
            window.setStatus("Chart saved to " + file);
        } catch (IOException e) {
            showProblem("Cannot export", file + ": " + e.getMessage());
        }
    }

    private void recordReplayGif() {
        Replayable replayed = window.replayed();
        if (replayed == null) {
            showProblem("Nothing to record", "no genome is replayed yet");
            return;
        }
        Optional<Path> chosen = choose("Record the replay as a GIF", true,
                new FileNameExtensionFilter("GIF animations (*.gif)", "gif"));
        if (chosen.isEmpty()) {
            return;
        }
        Path file = withExtension(chosen.get(), ".gif");
        window.setStatus("Recording " + file + " ...");
        recorder.submit(() -> {
            String message;
            try {
                int frames = ReplayGif.write(replayed.track(), file);
                message = "Recorded " + file + " (" + frames + " frames)";
            } catch (IOException e) {
                message = "Cannot record " + file + ": " + e.getMessage();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return;
            }
            String shown = message;
            SwingUtilities.invokeLater(() -> window.setStatus(shown));
        });
    }

    private Optional<Path> choose(String title, boolean save, FileNameExtensionFilter filter) {
        JFileChooser chooser = new JFileChooser(lastFolder);
        chooser.setDialogTitle(title);
        chooser.setFileFilter(filter);
        int answer = save ? chooser.showSaveDialog(window) : chooser.showOpenDialog(window);
        if (answer != JFileChooser.APPROVE_OPTION) {
            return Optional.empty();
        }
        lastFolder = chooser.getCurrentDirectory();
        return Optional.of(chooser.getSelectedFile().toPath());
    }

    private static Path withExtension(Path file, String extension) {
        String name = file.getFileName().toString();
        return name.toLowerCase(Locale.ROOT).endsWith(extension) ? file : file.resolveSibling(name + extension);
    }

    void dispose() {
        recorder.shutdownNow();
    }
}
