package net.geneticreanimation.io;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * The files a command reads, as one list that every output it writes is checked against
 * ({@link OutputFiles#check(String, Path, ReadFiles)}): its genomes and populations, run
 * folders, settings files, body files, experiment files, and every file these name (a settings
 * file's or an experiment's {@code body=FILE}, a genome's {@code run.properties} or own
 * settings). A command adds what it reads as it knows it; the settings files are read again
 * here only for the body file they name, and only if they are regular files (a pipe is never
 * read twice). Not thread-safe: one command builds one.
 */
public final class ReadFiles {
    private final List<Path> files = new ArrayList<>();

    /** A list of {@code files} (genomes, populations, folders: files named as they are). */
    public static ReadFiles of(Path... files) {
        ReadFiles reads = new ReadFiles();
        for (Path file : files) {
            reads.file(file);
        }
        return reads;
    }

    /** Adds a file read as it is (a genome, a population, a chart's statistics); null adds nothing. */
    public ReadFiles file(Path file) {
        if (file != null) {
            files.add(file);
        }
        return this;
    }

    /** Adds a settings file and the body file it names. */
    public ReadFiles settings(Path file) {
        file(file);
        if (file != null && Files.isRegularFile(file)) {
            try {
                values(SettingsFile.read(file));
            } catch (InputFileException e) {
                // The command refuses the file itself, naming its line; its body is not known here.
            }
        }
        return this;
    }

    /** Adds the body file that {@code values} name (options such as {@code --body}, an experiment's arm). */
    public ReadFiles values(SettingValues values) {
        if (values.has(Setting.BODY)) {
            BodyFile.pathIn(values.get(Setting.BODY).text()).ifPresent(files::add);
        }
        return this;
    }

    /**
     * Adds a genome or population file with the settings a replay of it reads: the
     * {@code run.properties} of its folder and its own settings file, with their body files.
     */
    public ReadFiles genome(Path file) {
        file(file);
        settings(SavedGenome.besideSettings(file));
        return settings(SavedGenome.ownSettings(file));
    }

    /** Adds a run folder and the files of it a reader opens ({@link RunFolder#SETTINGS}, {@link RunFolder#STATS}). */
    public ReadFiles runFolder(Path folder) {
        file(folder);
        file(folder.resolve(RunFolder.SETTINGS));
        return file(folder.resolve(RunFolder.STATS));
    }

    /** The files, in the order added. */
    public List<Path> list() {
        return Collections.unmodifiableList(files);
    }
}
