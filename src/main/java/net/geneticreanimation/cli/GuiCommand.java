package net.geneticreanimation.cli;

import java.awt.AWTError;
import java.awt.GraphicsEnvironment;
import java.awt.HeadlessException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.EnumSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.Callable;
import net.geneticreanimation.base.Keyed;
import net.geneticreanimation.gui.DisplayScale;
import net.geneticreanimation.gui.Viewer;
import net.geneticreanimation.gui.View;
import net.geneticreanimation.gui.ViewerRequest;
import net.geneticreanimation.gui.editor.BodyDraft;
import net.geneticreanimation.gui.editor.BodyText;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.ReadFiles;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.io.SettingsFile;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code gui} (and the program with no command): the viewer window. */
@Command(name = "gui",
        description = {"Open the viewer window: evolve live, replay any generation's best, plot fitness.",
                "A run (F5) writes the same folder as evolve; the chart shows min, mean and max",
                "fitness as each generation finishes. The settings below fill the window's",
                "fields; the run starts when you press Start, or at once with --screenshot or",
                "--exit-when-done (for scripts and figures). 'gui DIR' shows the run folder DIR",
                "(complete, cut short, or still being written), writing nothing; --resume DIR",
                "continues a run that was cut short."})
public final class GuiCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Mixin
    SettingsOptions settings;

    @Mixin
    ThreadsOption threads;

    @CommandLine.Parameters(index = "0", arity = "0..1", paramLabel = "DIR",
            description = "A run folder to show: its whole history, every generation's best replayable; if another process is writing it, new generations appear as they are written. Nothing is written.")
    Path runFolder;

    @Option(names = "--out", paramLabel = "DIR", description = "Run folder of the first run (default: a new folder under runs/, or, installed, under the user's runs folder that the examples command names).")
    Path out;

    @Option(names = "--resume", paramLabel = "DIR",
            description = "Continue the run in DIR at once, as evolve --resume does, showing the generations already in it.")
    Path resume;

    @Option(names = "--screenshot", paramLabel = "OUT.png",
            description = "Start evolving at once; when the run is done, replay the last generation's best to its end and save a PNG picture of the window.")
    Path screenshot;

    @Option(names = "--show", paramLabel = "VIEW", split = ",", completionCandidates = View.Keys.class,
            description = "Views to show from the start, any of: ${COMPLETION-CANDIDATES} (the View menu says what each shows).")
    List<String> show = List.of();

    @Option(names = "--exit-when-done", description = "Start evolving at once and close the window when the run is done (after --screenshot); exit 0 if the run and the screenshot succeeded.")
    boolean exitWhenDone;

    @Option(names = "--edit", paramLabel = "FILE",
            description = "Open the body editor on the body file FILE (a new body if FILE does not exist yet; Save writes it there). With --screenshot, a picture of the editor; with --exit-when-done, close once it is taken.")
    Path edit;

    @Override
    public Integer call() throws Exception {
        int threadCount = threads.count();
        if (edit != null) {
            return edit(threadCount);
        }
        Set<View> views = views();
        if (screenshot != null) {
            ReadFiles reads = settings.addReadsTo(new ReadFiles());
            for (Path folder : new Path[] {runFolder, resume}) {
                if (folder != null) {
                    reads.runFolder(folder);
                }
            }
            OutputFiles.check("--screenshot", screenshot, reads);
        }
        if (resume != null) {
            if (runFolder != null) {
                throw new CommandLine.ParameterException(spec.commandLine(), "give a run folder to show or"
                        + " --resume DIR to continue, not both");
            }
            return resume(threadCount, views);
        }
        if (runFolder != null) {
            settings.refuseWithRun("a run folder is shown", out != null ? List.of("--out") : List.of());
            return open(spec, ViewerRequest.showing(RunHistory.read(runFolder), threadCount, Version.current())
                    .scripted(Optional.ofNullable(screenshot), exitWhenDone).showingViews(views));
        }
        RunConfig config = settings.resolve(SettingsFile.defaults());
        if ((screenshot != null || exitWhenDone) && out != null) {
            // Nobody is there to read a dialog: a folder the run cannot take is refused here, as evolve refuses it.
            RunFolder.checkNew(out);
        }
        return open(spec, ViewerRequest.starting(config, threadCount, Optional.ofNullable(out), Version.current())
                .scripted(Optional.ofNullable(screenshot), exitWhenDone).showingViews(views));
    }

    /** The window with the body editor on {@code edit}: its settings the window's, scripted by --screenshot and --exit-when-done. */
    private int edit(int threadCount) throws Exception {
        if (runFolder != null || resume != null || out != null) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--edit opens the body editor: give no run"
                    + " folder, --resume or --out with it");
        }
        if (screenshot != null) {
            OutputFiles.check("--screenshot", screenshot, List.of(edit));
        }
        BodyDraft draft = Files.exists(edit) ? BodyText.open(edit) : BodyDraft.empty(BodyText.nameOf(edit));
        RunConfig config = settings.resolve(SettingsFile.defaults());
        ViewerRequest request = ViewerRequest.starting(config, threadCount, Optional.empty(), Version.current())
                .showingViews(views());
        String name = spec.qualifiedName();
        DisplayScale.chooseBeforeTheToolkit();
        Optional<String> noDisplay = displayProblem();
        if (noDisplay.isPresent()) {
            spec.commandLine().getErr().println(name + ": " + noDisplay.get());
            return ExitCode.FAILURE;
        }
        Optional<String> problem = Viewer.edit(request, draft, Optional.of(edit), Optional.ofNullable(screenshot),
                exitWhenDone);
        if (problem.isPresent()) {
            spec.commandLine().getErr().println(name + ": " + problem.get());
            return ExitCode.FAILURE;
        }
        return ExitCode.OK;
    }

    /** The window continuing the run in {@code resume}, read and checked before any window opens. */
    private int resume(int threadCount, Set<View> views) throws Exception {
        settings.refuseWithResume(out != null ? List.of("--out") : List.of());
        RunHistory saved = RunHistory.read(resume);
        if (saved.complete()) {
            spec.commandLine().getOut().println(spec.qualifiedName() + ": " + saved.completeText()
                    + "; to look at it, open it with: " + Invocation.command() + " gui " + GenerationReport.shellWord(
                    resume.toString()));
            return ExitCode.OK;
        }
        if (!saved.foreignFiles().isEmpty()) {
            throw new CommandLine.ParameterException(spec.commandLine(), saved.whyNotContinuable());
        }
        return open(spec, ViewerRequest.resuming(saved, threadCount, Version.current())
                .scripted(Optional.ofNullable(screenshot), exitWhenDone).showingViews(views));
    }

    /** The views given with --show. */
    private Set<View> views() {
        Set<View> views = EnumSet.noneOf(View.class);
        for (String name : show) {
            View view = Keyed.byKey(View.class, name.strip()).orElseThrow(() -> new CommandLine.ParameterException(
                    spec.commandLine(), "--show: no view '" + name + "'; the views are " + View.keys()));
            views.add(view);
        }
        return views;
    }

    /** The window showing the run folder in {@code history}: {@code replay DIR}. */
    static int openRun(CommandLine.Model.CommandSpec spec, RunHistory history) throws InterruptedException {
        return open(spec, ViewerRequest.showing(history, Runtime.getRuntime().availableProcessors(),
                Version.current()));
    }

    /** The window with the built-in defaults: what the program does with no command. */
    static int openWithDefaults(CommandLine.Model.CommandSpec spec) throws InterruptedException {
        return open(spec, ViewerRequest.starting(RunConfig.defaults(), Runtime.getRuntime().availableProcessors(),
                Optional.empty(), Version.current()));
    }

    /** The window replaying {@code saved}, with its settings in the fields. */
    static int openWindow(CommandLine.Model.CommandSpec spec, SavedGenome saved) throws InterruptedException {
        return open(spec, ViewerRequest.replaying(saved, Runtime.getRuntime().availableProcessors(),
                Version.current()));
    }

    /** Why no window can be opened, if so: no display at all, or one that cannot be reached. */
    private static Optional<String> displayProblem() {
        if (GraphicsEnvironment.isHeadless()) {
            return Optional.of("no display to open a window on (is DISPLAY set?)");
        }
        try {
            GraphicsEnvironment.getLocalGraphicsEnvironment().getScreenDevices();
            return Optional.empty();
        } catch (AWTError | HeadlessException e) {
            return Optional.of("no display to open a window on: " + e.getMessage().replaceFirst("\\.$", ""));
        }
    }

    private static int open(CommandLine.Model.CommandSpec spec, ViewerRequest request) throws InterruptedException {
        String name = spec.qualifiedName();
        DisplayScale.chooseBeforeTheToolkit();
        Optional<String> noDisplay = displayProblem();
        if (noDisplay.isPresent()) {
            spec.commandLine().getErr().println(name + ": " + noDisplay.get()
                    + "; use 'evolve', or 'replay FILE --headless' or '--gif OUT.gif'");
            return ExitCode.FAILURE;
        }
        Optional<String> problem = Viewer.show(request);
        if (problem.isPresent()) {
            spec.commandLine().getErr().println(name + ": " + problem.get());
            return ExitCode.FAILURE;
        }
        return ExitCode.OK;
    }
}
