package net.geneticreanimation.run;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.search.Archives;
import net.geneticreanimation.search.CmaEsBreeder;
import net.geneticreanimation.search.CmaState;

/**
 * A search's states kept in its run folder, one file per generation
 * ({@link RunFolder#searchStateFileName}; an archive: {@link RunFolder#archiveFileName}), each written atomically. A state that cannot be read
 * is a {@link Unreadable}, which the run turns into the {@link InputFileException} it carries.
 * Not thread-safe.
 */
final class FolderStates implements CmaEsBreeder.States, Archives {
    /** A state file that is missing or does not hold a state. */
    static final class Unreadable extends RuntimeException {
        private final transient InputFileException problem;

        Unreadable(InputFileException problem) {
            super(problem.getMessage(), problem);
            this.problem = problem;
        }

        InputFileException problem() {
            return problem;
        }
    }

    private final RunFolder folder;

    FolderStates(RunFolder folder) {
        this.folder = folder;
    }

    @Override
    public void save(int generation, CmaState state) {
        try {
            AtomicFiles.write(folder.searchStateFile(generation), state.text());
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Override
    public CmaState load(int generation) {
        try {
            return CmaState.parse(Files.readString(folder.searchStateFile(generation)));
        } catch (NoSuchFileException e) {
            throw new Unreadable(new InputFileException(folder.searchStateFile(generation), 1, "is missing: a run "
                    + "with algorithm=cma-es keeps the state of each generation here; was the folder made by "
                    + "another algorithm?"));
        } catch (IOException | IllegalArgumentException e) {
            throw new Unreadable(new InputFileException(folder.searchStateFile(generation), 1,
                    "does not hold a search state: " + e.getMessage()));
        }
    }

    @Override
    public void saveArchive(int generation, String text) {
        try {
            AtomicFiles.write(folder.archiveFile(generation), text);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Override
    public Archives.Saved loadArchive(int generation) {
        java.nio.file.Path file = folder.archiveFile(generation);
        try {
            return new Archives.Saved(file, Files.readString(file));
        } catch (NoSuchFileException e) {
            throw new Archives.Unreadable(file, 1, "is missing: a run with algorithm=novelty or map-elites keeps the"
                    + " archive after each generation here; was the folder made by another algorithm?");
        } catch (IOException e) {
            throw new Archives.Unreadable(file, 1, "cannot be read: " + e.getMessage());
        }
    }
}
