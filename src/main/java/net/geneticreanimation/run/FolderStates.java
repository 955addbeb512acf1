package net.geneticreanimation.run;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import net.geneticreanimation.io.AtomicFiles;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.search.CmaEsBreeder;
import net.geneticreanimation.search.CmaState;

/**
 * A search's states kept in its run folder, one file per generation
 * ({@link RunFolder#searchStateFileName}), each written atomically. A state that cannot be read
 * is a {@link Unreadable}, which the run turns into the {@link InputFileException} it carries.
 * Not thread-safe.
 */
final class FolderStates implements CmaEsBreeder.States {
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
}
