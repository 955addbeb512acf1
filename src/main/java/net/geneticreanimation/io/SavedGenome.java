package net.geneticreanimation.io;

import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.sim.ReplayTrack;

/**
 * A genome picked from a saved population or genome file, with the settings to replay it:
 * those of its own settings file ({@link #ownSettings}) if there is one, else of the
 * {@code run.properties} beside the file, else the built-in defaults, in each case
 * overridden by an explicit {@code --config} file. Immutable.
 *
 * @param file            where it was read from
 * @param index           its 0-based position in that file
 * @param genome          the genome
 * @param recordedFitness the fitness the file records (NaN if it records none)
 * @param config          the settings to simulate it with
 * @param settingsSource  a human-readable account of where the settings came from
 */
public record SavedGenome(Path file, int index, Genome genome, double recordedFitness, RunConfig config,
                          String settingsSource) {
    /** How the settings file of a genome saved on its own ends. */
    public static final String OWN_SETTINGS_SUFFIX = ".settings.properties";

    /**
     * Loads the individual at {@code index} of {@code file}, or its fittest by recorded fitness
     * (ignoring NaN; ties go to the first) when {@code index} is empty.
     */
    public static SavedGenome load(Path file, Optional<Integer> index, Optional<Path> configOverride)
            throws InputFileException, InvalidSettingException {
        if (CreatureCard.isCard(file)) {
            return fromCard(file, index, configOverride);
        }
        Settings settings = settings(file, configOverride);
        PopulationFile.Contents contents = PopulationFile.readKeepingBytes(file, settings.config());
        settings = ofTask(file, settings, contents);
        List<PopulationFile.Entry> entries = contents.entries();
        int chosen = index.orElseGet(() -> fittest(entries));
        if (chosen < 0 || chosen >= entries.size()) {
            throw new InputFileException(file, 0, "has " + entries.size() + " individuals; index " + chosen
                    + " is outside 0.." + (entries.size() - 1));
        }
        PopulationFile.Entry entry = entries.get(chosen);
        return new SavedGenome(file, chosen, entry.genome(), entry.recordedFitness(), settings.config(),
                settings.source());
    }

    /** Every individual of {@code file}, in order, each with the settings {@link #load} would give it. */
    public static List<SavedGenome> loadAll(Path file, Optional<Path> configOverride)
            throws InputFileException, InvalidSettingException {
        if (CreatureCard.isCard(file)) {
            return List.of(fromCard(file, Optional.empty(), configOverride));
        }
        Settings settings = settings(file, configOverride);
        PopulationFile.Contents contents = PopulationFile.readKeepingBytes(file, settings.config());
        settings = ofTask(file, settings, contents);
        List<PopulationFile.Entry> entries = contents.entries();
        List<SavedGenome> all = new ArrayList<>(entries.size());
        for (int i = 0; i < entries.size(); i++) {
            PopulationFile.Entry entry = entries.get(i);
            all.add(new SavedGenome(file, i, entry.genome(), entry.recordedFitness(), settings.config(),
                    settings.source()));
        }
        return all;
    }

    /**
     * {@code genomes} of {@code file}, a file of another kind (a search's archive), with their
     * {@code recorded} fitness, each given the settings {@link #load} would give a genome of that
     * file; every genome must have the settings' genome length, or the file is refused at line
     * {@code genesLine} (where it states its genes). Its lives may come from any generation, so a
     * run whose terrain varies by generation is refused: the file does not say in which world each
     * was scored.
     */
    public static List<SavedGenome> of(Path file, List<Genome> genomes, List<Double> recorded, int genesLine,
                                       Optional<Path> configOverride) throws InputFileException, InvalidSettingException {
        Settings settings = settings(file, configOverride, false);
        if (settings.config().variesByGeneration()) {
            String varies = settings.config().physics().habitat().varies() != net.geneticreanimation.sim.Habitat.Varies.NEVER
                    ? "terrain varies" : "follow targets vary";
            throw new InputFileException(file, 0, "is the archive of a run whose " + varies + " by generation, and"
                    + " does not say in which generation's world each life was scored: replay it from its generation"
                    + " file (the window's map of behaviours finds it)");
        }
        int length = settings.config().genomeLength();
        List<SavedGenome> all = new ArrayList<>(genomes.size());
        for (int i = 0; i < genomes.size(); i++) {
            if (genomes.get(i).length() != length) {
                throw new InputFileException(file, genesLine, "holds genomes of " + genomes.get(i).length()
                        + " genes; the settings read with it (" + settings.source() + ") need " + length);
            }
            all.add(new SavedGenome(file, i, genomes.get(i), recorded.get(i), settings.config(), settings.source()));
        }
        return all;
    }

    /** The one individual of a creature card, with the card's own settings, which no other file overrides. */
    private static SavedGenome fromCard(Path file, Optional<Integer> index, Optional<Path> configOverride)
            throws InputFileException, InvalidSettingException {
        if (configOverride.isPresent()) {
            throw new InvalidSettingException("--config", "a creature card holds every setting of its life; "
                    + "--config does not apply to " + file);
        }
        if (index.isPresent() && index.get() != 0) {
            throw new InputFileException(file, 0, "a creature card holds 1 individual; index " + index.get()
                    + " is outside 0..0");
        }
        return CreatureCard.read(file).saved(file);
    }

    private record Settings(RunConfig config, String source, boolean builtIn) {
    }

    /**
     * {@code settings} for a file whose fitness is of {@code contents.task()}: the built-in
     * defaults take the file's task (it is all there is to go on); settings read from a file
     * must be of that task, or the file is refused.
     */
    private static Settings ofTask(Path file, Settings settings, PopulationFile.Contents contents)
            throws InputFileException, InvalidSettingException {
        if (settings.builtIn() && contents.task() != settings.config().physics().task()) {
            RunConfig config = RunConfig.layered(SettingsFile.defaults(), List.of(), SettingValues.empty()
                    .with(Setting.TASK, contents.task().key(), file + ":" + contents.taskLine()));
            settings = new Settings(config, settings.source() + ", task " + contents.task().key() + " as the file says",
                    true);
        }
        TaskLine.check(file, contents.taskLine(), contents.taskStated(), contents.task(), settings.config().physics().task(),
                "the settings read with it (" + settings.source() + ")");
        return settings;
    }

    private static Settings settings(Path file, Optional<Path> configOverride)
            throws InputFileException, InvalidSettingException {
        return settings(file, configOverride, true);
    }

    /** As {@link #settings(Path, Optional)}; {@code byGeneration}: in the world of the generation the file's name says. */
    private static Settings settings(Path file, Optional<Path> configOverride, boolean byGeneration)
            throws InputFileException, InvalidSettingException {
        SettingValues base = SettingsFile.defaults();
        String source = "built-in defaults";
        boolean builtIn = configOverride.isEmpty();
        Path own = ownSettings(file);
        Path beside = Files.isRegularFile(own) ? own : besideSettings(file);
        // Anything of that name is read, so a folder or a FIFO there is refused rather than ignored.
        if (Files.exists(beside, LinkOption.NOFOLLOW_LINKS)) {
            base = base.overriddenBy(SettingsFile.readRun(beside));
            source = beside.toString();
            builtIn = false;
        }
        if (configOverride.isPresent()) {
            source = source + " + " + configOverride.get();
        }
        // The settings first: they say how long the genomes in the file must be.
        RunConfig config = RunConfig.layered(base, configOverride.stream().toList(), SettingValues.empty());
        int generation = file.getFileName() == null ? -1 : RunFolder.generationOf(file.getFileName().toString());
        if (byGeneration && config.variesByGeneration() && generation >= 0) {
            // A genome of a run whose terrain varies lives in its own generation's world.
            String world = config.physics().habitat().varies() != net.geneticreanimation.sim.Habitat.Varies.NEVER
                    ? "terrain" : "targets";
            config = config.inGeneration(generation);
            source = source + ", generation " + generation + "'s " + world;
        }
        return new Settings(config, source, builtIn);
    }

    /** Its caption: its folder, file name and index, e.g. "tumbler/best.txt #0". */
    public String caption() {
        Path absolute = file.toAbsolutePath().normalize();
        Path folder = absolute.getParent() == null ? null : absolute.getParent().getFileName();
        return (folder == null ? "" : folder + "/") + absolute.getFileName() + " #" + index;
    }

    /** Its replay, to be simulated, captioned with {@link #caption()}. */
    public ReplayTrack track() {
        return new ReplayTrack(caption(), genome, config.physics(), config.blueprint(), config.lifespan(),
                recordedFitness);
    }

    /**
     * The settings file of a genome saved on its own (e.g. {@code worm.txt}: {@code
     * worm.settings.properties} beside it), which a replay reads before any {@code run.properties}
     * of the folder. It is named after the genome, never {@code run.properties}, so saving a
     * genome never makes its folder look like a run folder.
     */
    public static Path ownSettings(Path file) {
        Path absolute = file.toAbsolutePath();
        String name = absolute.getFileName().toString();
        String stem = name.toLowerCase(Locale.ROOT).endsWith(".txt") ? name.substring(0, name.length() - 4) : name;
        return absolute.resolveSibling(stem + OWN_SETTINGS_SUFFIX);
    }

    /** The {@code run.properties} in the folder of {@code file}. */
    public static Path besideSettings(Path file) {
        Path parent = file.toAbsolutePath().getParent();
        return parent.resolve(RunFolder.SETTINGS);
    }

    static int fittest(List<PopulationFile.Entry> entries) {
        int best = -1;
        for (int i = 0; i < entries.size(); i++) {
            double f = entries.get(i).recordedFitness();
            if (!Double.isNaN(f) && (best < 0 || f > entries.get(best).recordedFitness())) {
                best = i;
            }
        }
        return Math.max(best, 0);
    }
}
