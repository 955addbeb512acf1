package net.geneticreanimation.io;

import java.nio.file.Path;
import java.util.Optional;
import net.geneticreanimation.sim.Task;

/**
 * The comment line by which {@code stats.csv} and the population files say which task their
 * fitness is of, and in what unit: {@code task jump, fitness in px} after the file's comment
 * mark. Written only for a task other than {@link Task#DISTANCE}, so the original's files and
 * a default run's keep their bytes. A file without it is of the task of the settings read with
 * it: of {@code distance} for files of runs made before tasks existed (their settings name none)
 * and of the run's own task for runs made before the line was written. Stateless.
 */
public final class TaskLine {
    /** The word that opens the line's text. */
    public static final String WORD = "task";

    private TaskLine() {
    }

    /** The line's text for {@code task}, without the comment mark: {@code task jump, fitness in px}. */
    public static String text(Task task) {
        return WORD + " " + task.key() + ", fitness in " + task.unit();
    }

    /** Whether a comment's text (after its mark, stripped) is meant as a task line. */
    static boolean isTaskLine(String text) {
        return text.startsWith(WORD + " ");
    }

    /**
     * The task a comment's text names, exactly as {@link #text} writes it.
     *
     * @throws InputFileException at {@code file}'s line {@code line} when it names no task or is not written so
     */
    static Task parse(Path file, int line, String text) throws InputFileException {
        String rest = text.substring(WORD.length()).strip();
        int comma = rest.indexOf(',');
        String key = comma < 0 ? rest : rest.substring(0, comma);
        Optional<Task> task = Task.ofKey(key);
        if (task.isEmpty()) {
            throw new InputFileException(file, line, "names no known task '" + Numbers.excerpt(key) + "' (one of "
                    + net.geneticreanimation.base.Keyed.keys(Task.ALL) + ")");
        }
        if (!text(task.get()).equals(text)) {
            throw new InputFileException(file, line, "is not written as this program writes it ('"
                    + text(task.get()) + "'); was it edited?");
        }
        return task.get();
    }

    /**
     * Refuses a file whose fitness is of {@code found} when the settings read with it are of
     * {@code expected}: a fitness of one task read as another's would be compared, plotted or
     * continued in the wrong unit.
     *
     * @param line   the file's task line, or the line where it would be (a file of {@code distance} has none)
     * @param stated whether the file has the line: a file without one is taken to be of {@code expected}
     */
    static void check(Path file, int line, boolean stated, Task found, Task expected, String settings)
            throws InputFileException {
        if (stated && found != expected) {
            throw new InputFileException(file, line, "holds fitness of task " + found.key() + " (" + found.unit()
                    + "), but " + settings + " are of task " + expected.key() + " (" + expected.unit() + ")");
        }
    }
}
