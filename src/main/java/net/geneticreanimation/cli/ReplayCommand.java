package net.geneticreanimation.cli;

import java.io.IOException;
import java.io.OutputStream;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.Pose;
import net.geneticreanimation.creature.Terrain;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.io.CreatureCard;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.Setting;
import net.geneticreanimation.io.OutputFiles;
import net.geneticreanimation.io.ReadFiles;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.render.ReplayGif;
import net.geneticreanimation.sim.Descriptor;
import net.geneticreanimation.sim.Gait;
import net.geneticreanimation.sim.Motion;
import net.geneticreanimation.sim.MotionSummary;
import net.geneticreanimation.sim.ReplayTrack;
import net.geneticreanimation.sim.Trial;
import picocli.CommandLine;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code replay}: simulate a saved genome again and compare with the fitness it was recorded with. */
@Command(name = "replay",
        description = {"Re-simulate a saved genome: a best-<g>.txt genome file, one individual of a "
                + "population file (the fittest by default), one life of a search's archive (archive-<g>.txt: the fittest,"
                + " or --index, or --cell of a map), or a creature card (*.creature, with its own settings). Settings come from the run.properties "
                + "beside the file, else the built-in defaults; --config overrides either.",
                "Opens the viewer window on it, unless --headless or --gif is given.",
                "With --headless --all: simulates every individual of one or more population files and "
                        + "prints one CSV line each, then a summary of how they moved (see docs/model.md); of an archive,"
                        + " every life, fittest first, with its recorded descriptors (and cell), which --check compares too."})
public final class ReplayCommand implements Callable<Integer> {
    @CommandLine.Spec
    private CommandLine.Model.CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "FILE", description = "Genome or population file (several with --all); "
            + "or a run folder, to show its whole history in the window (writing nothing).")
    List<Path> files;

    @Option(names = "--index", paramLabel = "I",
            description = "Which individual of a population file, from 0 (default: the fittest recorded); of a search's"
                    + " archive (archive-<g>.txt), its place in the file, as --all lists it.")
    Integer index;

    @Option(names = "--cell", paramLabel = "I,J", description = "Which elite of a MAP-Elites archive (archive-<g>.txt):"
            + " the one in this cell, an index from 0 per descriptor (default: the fittest).")
    String cell;

    @CommandLine.Mixin
    ConfigOption config;

    @Option(names = "--save-card", paramLabel = "OUT.creature",
            description = "Write the individual as a creature card, one file holding everything its replay needs "
                    + "(docs/cards.md); then stop, unless --headless or --gif is given too.")
    Path saveCard;

    @Option(names = "--name", paramLabel = "NAME", description = "With --save-card: the card's name (default: "
            + "the file's folder and name).")
    String cardName;

    @Option(names = "--note", paramLabel = "TEXT", description = "With --save-card: the card's note (default: "
            + "where it was saved from).")
    String cardNote;

    @Option(names = "--terrain", paramLabel = "TERRAIN", description = "Simulate on this terrain (a shipped one or a"
            + " terrain file, docs/terrains.md) instead of the run's own: how far what evolved on one world carries to"
            + " another. The recorded fitness stays the one on the run's terrain.")
    String terrain;

    @Option(names = "--task", paramLabel = "TASK", description = "Score under this task (docs/model.md) instead of"
            + " the run's own; not with --check, since the recorded fitness is the run's task's.")
    String task;

    @Option(names = "--follow-seed", paramLabel = "S", description = "With task follow: place the targets by this"
            + " seed instead of the run's, to re-score a follower on targets it did not evolve on; not with --check.")
    String followSeed;

    /**
     * A replay without a window: at least one of --headless and --gif, and what may be added to
     * them (picocli refuses --check or --trace alone, naming what they need).
     */
    static final class Simulation {
        @ArgGroup(exclusive = false, multiplicity = "1")
        Output output;

        @Option(names = "--check", description = "With --headless or --gif: exit 1 unless the recomputed fitness equals the recorded one exactly (with --all: every one).")
        boolean check;

        @Option(names = "--trace", paramLabel = "CSV",
                description = "With --headless or --gif: write every step's part positions (original pixels, y down) and angles, "
                        + "and the length of every joint's gap between its two parts' facing ends (px), to CSV: a worm's "
                        + "columns numbered (x0, ..., gap0, ...), another body's named by its parts and joints (x_torso, "
                        + "..., gap_hip-1, ...).")
        Path trace;

        @Option(names = "--save-body", paramLabel = "OUT.body",
                description = "With --headless or --gif: also write the genome's own body as a body file (an evolve-body "
                        + "run's individual has a body of its own), to evolve or replay it as a fixed body.")
        Path saveBody;
    }

    /** Where a replay without a window goes. */
    static final class Output {
        @Option(names = "--headless", description = "Simulate without a window and print recomputed and recorded fitness.")
        boolean headless;

        @Option(names = "--gif", paramLabel = "OUT.gif",
                description = "Record the replay to a looping animated GIF at the 1x pace, with no window (no display needed), and print the fitness as --headless does.")
        Path gif;
    }

    /** Every individual of each file, one CSV line each: the group is there exactly when --all is given. */
    static final class Every {
        @Option(names = "--all", required = true, description = "With --headless: every individual of each FILE, one CSV line each (file, index, "
                + "recorded and recomputed fitness, failed, gait, turns, airborne share and highest jump, both again after "
                + "step " + Gait.SETTLING_STEPS + "; for bodies with feet also torso up share, stepping feet, feet, alternating "
                + "share and take-offs after it; for a run of algorithm novelty or map-elites its descriptors), then a summary: on standard error, or on standard output with --csv.")
        boolean all;

        @Option(names = "--csv", paramLabel = "OUT", description = "With --all: write the CSV lines to OUT instead of standard output.")
        Path csvOut;
    }

    @ArgGroup(exclusive = false)
    Simulation simulation;

    @ArgGroup(exclusive = false)
    Every every;

    private boolean headless() {
        return simulation != null && simulation.output.headless;
    }

    private Path gif() {
        return simulation == null ? null : simulation.output.gif;
    }

    private Path trace() {
        return simulation == null ? null : simulation.trace;
    }

    private Path saveBody() {
        return simulation == null ? null : simulation.saveBody;
    }

    private boolean check() {
        return simulation != null && simulation.check;
    }

    private Path csvOut() {
        return every == null ? null : every.csvOut;
    }

    @Override
    public Integer call() throws Exception {
        if (index != null && index < 0) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--index must be at least 0, was " + index);
        }
        if ((cardName != null || cardNote != null) && saveCard == null) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--name and --note need --save-card");
        }
        if (cell != null && index != null) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--index and --cell both pick an individual;"
                    + " give one");
        }
        if (every != null) {
            if (saveCard != null) {
                throw new CommandLine.ParameterException(spec.commandLine(), "--all takes no --save-card");
            }
            return replayAll();
        }
        if (files.size() > 1) {
            throw new CommandLine.ParameterException(spec.commandLine(), "several files need --all");
        }
        Path file = files.get(0);
        if (Files.isDirectory(file)) {
            if (!Files.exists(file.resolve(RunFolder.SETTINGS))) {
                throw new InputFileException(file, 0, "is a folder that holds no run (it has no " + RunFolder.SETTINGS
                        + "); give a genome or population file, or a run folder");
            }
            if (headless() || gif() != null || index != null || cell != null || config.file().isPresent()
                    || saveCard != null) {
                throw new CommandLine.ParameterException(spec.commandLine(), file + " is a run folder: --headless,"
                        + " --gif, --index, --config and --save-card take one of its genome files, e.g. " + file.resolve(
                        RunFolder.bestFileName(0)));
            }
            return GuiCommand.openRun(spec, RunHistory.read(file));
        }
        SavedGenome saved = underTask(onTerrain(loadOne(file)));
        if (trace() != null) {
            OutputFiles.check("--trace", trace(), inputs());
        }
        if (gif() != null) {
            OutputFiles.check("--gif", gif(), inputs());
        }
        if (trace() != null && gif() != null && OutputFiles.sameFile(trace(), gif())) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--trace and --gif name the same file " + gif());
        }
        if (saveBody() != null) {
            OutputFiles.check("--save-body", saveBody(), inputs());
            for (Path other : java.util.Arrays.asList(trace(), gif())) {
                if (other != null && OutputFiles.sameFile(saveBody(), other)) {
                    throw new CommandLine.ParameterException(spec.commandLine(), "--save-body and another output name "
                            + "the same file " + other);
                }
            }
            BodyDefinition own = saved.config().blueprint().expressedIn(saved.genome().genes()).body();
            // The path on one comment line: a line break in it would make the rest of it a line of the body.
            String from = saved.file().toString().replaceAll("[\r\n]", "?");
            AtomicFiles.write(saveBody(), "# The body of " + from + " (individual " + saved.index() + ")\n"
                    + BodyFile.format(own));
            spec.commandLine().getOut().println("Wrote its body to " + saveBody());
        }
        if (saveCard != null) {
            writeCard(saved);
            if (!headless() && gif() == null) {
                return ExitCode.OK;
            }
        }
        if (!headless() && gif() == null) {
            return GuiCommand.openWindow(spec, saved);
        }
        Score score = null;
        if (gif() != null) {
            score = recordGif(saved);
        }
        Gait gait = null;
        work = Double.NaN;
        if (headless() || trace() != null) {
            Trial trial = new Trial(saved.genome(), saved.config().physics(), saved.config().blueprint());
            gait = new Gait(trial.blueprint().body(), saved.config().blueprint().body(), saved.config().physics().joint(),
                    saved.config().physics().habitat().terrain());
            if (trace() != null) {
                // Streamed to the file as it is simulated: a life of millions of steps never sits in memory.
                Gait observed = gait;
                AtomicFiles.write(trace(), out -> simulate(saved, trial, observed, out));
            } else {
                simulate(saved, trial, gait, null);
            }
            score = trial.score();
            work = trial.workPx();
        }
        return report(saved, score, gait);
    }

    /** The individual of {@code file} that --index or --cell picks: of a population file, a card or a search's archive. */
    private SavedGenome loadOne(Path file) throws Exception {
        if (ArchiveReplay.isArchive(file)) {
            return ArchiveReplay.read(file, config.file()).pick(spec.commandLine(), index, cell);
        }
        if (cell != null) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--cell picks an elite of a MAP-Elites archive"
                    + " (archive-<g>.txt); " + file + " is not one (give --index)");
        }
        return SavedGenome.load(file, Optional.ofNullable(index), config.file());
    }

    /** Writes {@code saved} as the card of --save-card, named and noted as given or as it suggests. */
    private void writeCard(SavedGenome saved) throws Exception {
        OutputFiles.check("--save-card", saveCard, inputs());
        for (Path other : java.util.Arrays.asList(trace(), gif(), saveBody())) {
            if (other != null && OutputFiles.sameFile(saveCard, other)) {
                throw new CommandLine.ParameterException(spec.commandLine(), "--save-card and another output name "
                        + "the same file " + other);
            }
        }
        CreatureCard from = CreatureCard.isCard(saved.file()) ? CreatureCard.read(saved.file()) : null;
        String name = cardName != null ? cardName : from != null ? from.name() : CreatureCard.suggestedName(saved);
        String note = cardNote != null ? cardNote : from != null ? from.note() : "Saved from " + saved.caption();
        String whyNotName = CreatureCard.whyNotName(name);
        String whyNotNote = CreatureCard.whyNotNote(note);
        if (whyNotName != null || whyNotNote != null) {
            throw new CommandLine.ParameterException(spec.commandLine(), whyNotName != null ? "--name: " + whyNotName
                    : "--note: " + whyNotNote);
        }
        new CreatureCard(name, note, saved.config(), saved.genome(), saved.recordedFitness())
                .write(saveCard, Version.current());
        spec.commandLine().getOut().println("Wrote the card " + saveCard + " (" + name.strip() + ")");
    }

    /** Simulates the whole life, each step observed by {@code gait} and, unless null, traced to {@code out}. */
    private void simulate(SavedGenome saved, Trial trial, Gait gait, OutputStream out) throws IOException {
        Writer csv = out == null ? null : new OutputStreamWriter(out, StandardCharsets.US_ASCII);
        net.geneticreanimation.sim.PhysicsSettings physics = saved.config().physics();
        sides = physics.task() == net.geneticreanimation.sim.Task.FOLLOW
                ? new net.geneticreanimation.sim.FollowSides(physics.followPeriod()) : null;
        int tracked = trial.blueprint().body().tracked();
        if (sides != null) {
            sides.observe(0, trial.body().xPx(tracked), trial.targetXPx());
        }
        StringBuilder line = new StringBuilder();
        if (csv != null) {
            csv.write(traceHeader(saved.config().blueprint().body(), ground(saved)));
        }
        while (trial.steps() < saved.config().lifespan() && trial.advance(1) == 1) {
            Pose pose = trial.pose();
            gait.observe(pose);
            if (sides != null) {
                sides.observe(trial.steps(), trial.body().xPx(tracked), trial.targetXPx());
            }
            if (csv != null) {
                line.setLength(0);
                appendTraceLine(line, trial.steps(), trial.score().fitness(), pose, trial.blueprint().body(),
                        ground(saved));
                line.insert(line.length() - 1, "," + trial.workPx());
                csv.append(line);
            }
        }
        if (csv != null) {
            csv.flush();
        }
    }

    /** {@code saved} on the terrain of {@code --terrain}, or as it is without it. */
    private SavedGenome onTerrain(SavedGenome saved) throws InvalidSettingException {
        if (terrain == null) {
            return saved;
        }
        RunConfig other = RunConfig.from(saved.config().toSettingValues(saved.settingsSource())
                .with(Setting.TERRAIN, terrain, "--terrain").with(Setting.TERRAIN_VARIES, "never", "--terrain"));
        return new SavedGenome(saved.file(), saved.index(), saved.genome(), saved.recordedFitness(), other,
                saved.settingsSource() + ", on terrain " + other.physics().habitat().terrain().name());
    }

    /** {@code saved} scored under {@code --task}, or as it is without it. */
    private SavedGenome underTask(SavedGenome saved) throws InvalidSettingException {
        saved = onFollowSeed(saved);
        if (task == null) {
            return saved;
        }
        if (net.geneticreanimation.sim.Task.ofKey(task).isEmpty()) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--task must be one of "
                    + net.geneticreanimation.base.Keyed.keys(net.geneticreanimation.sim.Task.ALL) + ", was '"
                    + task + "'");
        }
        if (check()) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--task re-scores under another task: the"
                    + " recorded fitness is the run's own task's, so it takes no --check");
        }
        RunConfig other = RunConfig.from(saved.config().toSettingValues(saved.settingsSource())
                .with(Setting.TASK, task, "--task").with(Setting.FOLLOW_VARIES,
                        task.equals(net.geneticreanimation.sim.Task.FOLLOW.key())
                        ? Setting.FOLLOW_VARIES.textIn(saved.config()) : "never", "--task"));
        return new SavedGenome(saved.file(), saved.index(), saved.genome(), saved.recordedFitness(), other,
                saved.settingsSource() + ", under task " + task);
    }

    /** {@code saved} with the follow targets of {@code --follow-seed}, or as it is without it. */
    private SavedGenome onFollowSeed(SavedGenome saved) throws InvalidSettingException {
        if (followSeed == null) {
            return saved;
        }
        if (check()) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--follow-seed re-scores on other targets:"
                    + " the recorded fitness is of the run's own, so it takes no --check");
        }
        String scoredUnder = task != null ? task : saved.config().physics().task().key();
        if (!scoredUnder.equals(net.geneticreanimation.sim.Task.FOLLOW.key())) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--follow-seed places the targets of task"
                    + " follow, but this replay scores task " + scoredUnder + " (give --task follow)");
        }
        RunConfig other = RunConfig.from(saved.config().toSettingValues(saved.settingsSource())
                .with(Setting.FOLLOW_SEED, followSeed, "--follow-seed").with(Setting.FOLLOW_VARIES, "never",
                        "--follow-seed"));
        return new SavedGenome(saved.file(), saved.index(), saved.genome(), saved.recordedFitness(), other,
                saved.settingsSource() + ", follow seed " + other.physics().followSeed());
    }

    /**
     * What this replay reads: the files, the settings beside each, its --config, and the body
     * files these name (outputs must be none of them).
     */
    private ReadFiles inputs() {
        ReadFiles inputs = new ReadFiles();
        for (Path file : files) {
            inputs.genome(file);
        }
        config.files().forEach(inputs::settings);
        return inputs;
    }

    /** The CSV header of {@code --all}; the column names of the original's measured results where they overlap. */
    static final String ALL_HEADER = "file,index,recorded_fitness,fitness,failed,gait,turns,airborne_share,"
            + "highest_jump_px,airborne_share_after_step_" + Gait.SETTLING_STEPS + ",highest_jump_after_step_"
            + Gait.SETTLING_STEPS + "_px,largest_bend_after_step_" + Gait.SETTLING_STEPS + ",folded_share_after_step_"
            + Gait.SETTLING_STEPS + ",work_px\n";
    /** The columns {@code --all} adds when some body has feet: the measures of walking and hopping. */
    static final String LEGGED_COLUMNS = ",torso_up_share_after_step_" + Gait.SETTLING_STEPS + ",stepping_feet,feet,"
            + "alternating_share_after_step_" + Gait.SETTLING_STEPS + ",take_offs_after_step_" + Gait.SETTLING_STEPS;

    private int replayAll() throws Exception {
        if (!headless() || index != null || gif() != null || trace() != null || saveBody() != null) {
            throw new CommandLine.ParameterException(spec.commandLine(),
                    "--all needs --headless and takes neither --index, --gif, --trace nor --save-body");
        }
        if (cell != null) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--all takes no --cell: it lists every elite");
        }
        if (csvOut() != null) {
            OutputFiles.check("--csv", csvOut(), inputs());
        }
        if (files.stream().anyMatch(ArchiveReplay::isArchive)) {
            return replayArchive();
        }
        List<List<SavedGenome>> populations = new ArrayList<>();
        for (Path file : files) {
            List<SavedGenome> population = new ArrayList<>();
            for (SavedGenome saved : SavedGenome.loadAll(file, config.file())) {
                population.add(underTask(onTerrain(saved)));
            }
            populations.add(population);
        }
        PrintWriter err = spec.commandLine().getErr();
        PrintWriter summaryOut = csvOut() == null ? err : spec.commandLine().getOut();
        boolean legged = populations.stream().anyMatch(p -> Gait.legged(p.get(0).config().blueprint().body()));
        // A run that bred by behaviour: each life's descriptors too, those of the first file's run.
        RunConfig firstConfig = populations.get(0).get(0).config();
        List<Descriptor> descriptors = populations.stream().anyMatch(p -> p.get(0).config().ga().algorithm()
                .byBehaviour()) ? firstConfig.behaviour().descriptors() : List.of();
        String header = legged ? ALL_HEADER.replace("\n", LEGGED_COLUMNS + "\n") : ALL_HEADER;
        for (Descriptor descriptor : descriptors) {
            header = header.replace("\n", ",descriptor_" + descriptor.key() + "\n");
        }
        StringBuilder csv = new StringBuilder(header);
        List<Motion> motions = new ArrayList<>();
        List<Double> recorded = new ArrayList<>();
        int mismatches = 0;
        if (csvOut() == null) {
            spec.commandLine().getOut().print(header);
        }
        for (List<SavedGenome> population : populations) {
            SavedGenome first = population.get(0);
            summaryOut.printf(Locale.ROOT, "%s: %d individuals (settings: %s, %d steps)%n", first.file(),
                    population.size(), first.settingsSource(), first.config().lifespan());
            summaryOut.flush();
            for (SavedGenome saved : population) {
                List<Descriptor> fitting = descriptors.stream().allMatch(d -> d.problemFor(saved.config().blueprint()
                        .body()) == null) ? descriptors : List.of();
                double[] values = new double[fitting.size()];
                Motion m = Motion.of(saved.genome(), saved.config().physics(), saved.config().blueprint(),
                        saved.config().lifespan(), fitting, values);
                StringBuilder described = new StringBuilder();
                for (int d = 0; d < descriptors.size(); d++) {
                    described.append(',').append(d < values.length ? Double.toString(values[d]) : "");
                }
                motions.add(m);
                if (!Double.isNaN(saved.recordedFitness())) {
                    recorded.add(saved.recordedFitness());
                }
                if (Double.compare(m.fitness(), saved.recordedFitness()) != 0) {
                    mismatches++;
                }
                String line = csvField(saved.file().toString()) + ',' + saved.index() + ',' + saved.recordedFitness()
                        + ',' + m.fitness() + ',' + m.failed() + ',' + m.gait() + ',' + m.turns() + ','
                        + m.airborneShare() + ',' + m.highestJumpPx() + ',' + m.settledAirborneShare() + ','
                        + m.settledHighestJumpPx() + ',' + m.settledLargestBend() + ',' + m.settledFoldedShare()
                        + ',' + m.workPx() + (legged ? legColumns(m) : "") + described + '\n';
                if (csvOut() == null) {
                    spec.commandLine().getOut().print(line);
                } else {
                    csv.append(line);
                }
            }
        }
        if (csvOut() == null) {
            spec.commandLine().getOut().flush();
        } else {
            OutputFiles.write("--csv", csvOut(), inputs(), csv.toString().getBytes(StandardCharsets.UTF_8));
            summaryOut.println("wrote " + csvOut());
        }
        printSummary(summaryOut, MotionSummary.of(motions), recorded, BodyDefinition.plural(
                populations.stream().map(p -> p.get(0).config().blueprint().body()).toList()));
        if (check()) {
            summaryOut.println(mismatches == 0 ? "  every recomputed fitness matches the recorded one exactly"
                    : "  MISMATCH: " + mismatches + " of " + motions.size() + " differ from the recorded fitness");
        }
        summaryOut.flush();
        return check() && mismatches > 0 ? ExitCode.FAILURE : ExitCode.OK;
    }

    /** {@code --all} of a search's archive, which is listed on its own. */
    private int replayArchive() throws Exception {
        if (files.size() > 1) {
            throw new CommandLine.ParameterException(spec.commandLine(), "--all lists a search's archive on its own;"
                    + " give it as the only FILE");
        }
        ArchiveReplay archive = ArchiveReplay.read(files.get(0), config.file());
        StringBuilder csv = csvOut() == null ? null : new StringBuilder();
        int code = archive.replayAll(spec.commandLine(), saved -> underTask(onTerrain(saved)), check(), csv);
        if (csv != null) {
            OutputFiles.write("--csv", csvOut(), inputs(), csv.toString().getBytes(StandardCharsets.UTF_8));
            spec.commandLine().getOut().println("wrote " + csvOut());
        }
        return code;
    }

    /** A line's legged columns: empty fields for a body without feet among legged ones. */
    static String legColumns(Motion m) {
        return m.legs().map(legs -> "," + legs.torsoUpShare() + ',' + legs.steppingFeet() + ',' + legs.feet() + ','
                + legs.alternatingShare() + ',' + legs.takeOffs()).orElse(",,,,,");
    }

    /** The summary of {@code --all}, counting {@code what} ("worms", or "animals" of other bodies). */
    static void printSummary(PrintWriter out, MotionSummary s, List<Double> recorded, String what) {
        out.printf(Locale.ROOT, "%d %s, %d failed%n", s.worms(), what, s.failed());
        out.printf(Locale.ROOT, "  fitness median %.1f px (p10 %.1f, p90 %.1f)%n", s.fitnessMedian(), s.fitnessP10(),
                s.fitnessP90());
        out.printf(Locale.ROOT, "  moving > %.0f px forward: %.1f %% (> %.0f px: %.1f %%)%n", MotionSummary.MOVING_PX,
                100 * s.movingShare(), MotionSummary.FAR_PX, 100 * s.farShare());
        out.printf(Locale.ROOT, "  after step %d: median airborne share %.2f, median highest jump %.1f px, "
                        + "jumping >= %.0f px: %.1f %%%n", Gait.SETTLING_STEPS, s.settledAirborneMedian(),
                s.settledJumpMedian(), MotionSummary.JUMP_PX, 100 * s.jumpingShare());
        out.printf(Locale.ROOT, "  rolling (|turns| >= %.0f): %.1f %%%n", Gait.ROLLING_TURNS, 100 * s.rollingShare());
        out.printf(Locale.ROOT, "  folding after step %d: largest bend %.2f rad, joint-steps bent past %.1f rad: %.1f %%%n",
                Gait.SETTLING_STEPS, s.largestBend(), Gait.FOLDED_BEND, 100 * s.foldedShare());
        out.printf(Locale.ROOT, "  gaits %s: %s%n", s.gaitNames(), s.gaitCounts());
        if (!recorded.isEmpty()) {
            double[] sorted = recorded.stream().mapToDouble(Double::doubleValue).sorted().toArray();
            out.printf(Locale.ROOT, "  recorded fitness median %.1f px%n", MotionSummary.percentile(sorted, 50));
        }
    }

    /** A file name as a CSV field: quoted when it holds a comma, quote or line break. */
    static String csvField(String text) {
        if (text.indexOf(',') < 0 && text.indexOf('"') < 0 && text.indexOf('\n') < 0 && text.indexOf('\r') < 0) {
            return text;
        }
        return '"' + text.replace("\"", "\"\"") + '"';
    }

    /**
     * The CSV header of {@code --trace} for {@code body}: x, y and angle of each part, then the
     * gap of each joint. A worm's columns are numbered (x0, y0, angle0, ..., gap0, ...); any other
     * body's are named by its parts and joints (x_torso, ..., gap_hip-1, ...), which a body file
     * keeps to letters, digits, - and _, so they need no quoting.
     */
    /** The terrain a trace gives the ground height under each part of, or null on flat ground (no such columns). */
    private static Terrain ground(SavedGenome saved) {
        Terrain ground = saved.config().physics().habitat().terrain();
        return ground.isFlat() ? null : ground;
    }

    static String traceHeader(BodyDefinition body) {
        return traceHeader(body, null);
    }

    /** The trace's header; with a terrain, a column of the ground's y under each part's centre after the gaps. */
    static String traceHeader(BodyDefinition body, Terrain ground) {
        boolean worm = body.isWorm();
        StringBuilder header = new StringBuilder("step,fitness");
        for (int i = 0; i < body.partCount(); i++) {
            String part = worm ? Integer.toString(i) : "_" + body.part(i).name();
            header.append(",x").append(part).append(",y").append(part).append(",angle").append(part);
        }
        for (int gap = 0; gap < body.jointCount(); gap++) {
            header.append(",gap").append(worm ? Integer.toString(gap) : "_" + body.joint(gap).name());
        }
        for (int i = 0; ground != null && i < body.partCount(); i++) {
            header.append(",ground").append(worm ? Integer.toString(i) : "_" + body.part(i).name());
        }
        return header.append(",work_px\n").toString();
    }

    private static void appendTraceLine(StringBuilder csv, int step, double fitness, Pose pose, BodyDefinition body,
                                        Terrain ground) {
        csv.append(step).append(',').append(fitness);
        for (int i = 0; i < pose.parts(); i++) {
            csv.append(',').append(pose.x(i)).append(',').append(pose.y(i)).append(',').append(pose.angle(i));
        }
        for (int gap = 0; gap < body.jointCount(); gap++) {
            csv.append(',').append(body.gapLengthPx(gap, pose));
        }
        for (int i = 0; ground != null && i < pose.parts(); i++) {
            csv.append(',').append(ground.groundYPx(pose.x(i)));
        }
        csv.append('\n');
    }

    private Score recordGif(SavedGenome saved) throws IOException, InterruptedException {
        if (!ReplayTrack.holds(saved.config().lifespan())) {
            throw new CommandLine.ParameterException(spec.commandLine(),
                    ReplayTrack.tooLong(saved.config().lifespan(), "record"));
        }
        ReplayTrack track = saved.track();
        int frames = ReplayGif.write(track, gif());
        spec.commandLine().getOut().printf(Locale.ROOT, "wrote %s (%d frames)%n", gif(), frames);
        return track.finalScore();
    }

    /** The work the drives did in the headless replay, kg·px²/s², or NaN. */
    private double work = Double.NaN;
    /** The follow task's targets reached on each side, of the life simulated; null for another task. */
    private net.geneticreanimation.sim.FollowSides sides;

    /** Prints recomputed and recorded fitness (and the gait, when {@code gait} is not null). */
    private int report(SavedGenome saved, Score score, Gait gait) {
        PrintWriter out = spec.commandLine().getOut();
        double recorded = saved.recordedFitness();
        boolean match = Double.compare(score.fitness(), recorded) == 0;
        out.printf(Locale.ROOT, "%s #%d (settings: %s, %d steps)%n", saved.file(), saved.index(), saved.settingsSource(),
                saved.config().lifespan());
        out.println("  task: " + saved.config().physics().task().key() + " (" + saved.config().physics().task().unit() + ")");
        out.println("  recomputed fitness: " + score.fitness() + (score.failed() ? " (simulation failed)" : ""));
        out.println("  recorded fitness:   " + recorded);
        if (gait != null) {
            out.println("  gait: " + gait);
        }
        if (!Double.isNaN(work)) {
            out.println("  work of the drives: " + work + " kg px^2/s^2");
        }
        if (sides != null) {
            out.println("  follow targets reached (closed half the distance before it moved): " + sides);
        }
        if (match) {
            out.println("  exact match");
        } else if (Double.isNaN(recorded)) {
            out.println("  no recorded fitness to compare with");
        } else {
            out.println("  MISMATCH: differs by " + (score.fitness() - recorded));
        }
        return check() && !match ? ExitCode.FAILURE : ExitCode.OK;
    }
}
