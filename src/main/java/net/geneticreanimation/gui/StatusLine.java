package net.geneticreanimation.gui;

import java.nio.file.Path;
import java.util.Locale;
import java.util.Objects;

/**
 * The words of the status line, from values: the latest {@link Message} (whose {@link Kind}
 * says what it is about, so nothing is decided by how its text begins) and, while a run
 * evolves, its {@link Progress}. Stateless.
 */
final class StatusLine {
    /** What a message is about. */
    enum Kind {
        /** What to do first; the first replay's message replaces it. */
        READY(true),
        /** What is replayed; the next replay's message replaces it, so it is never stale. */
        REPLAYING(true),
        /** What came of something done: a run opened, ended, a file saved; stays until the next. */
        NOTE(false),
        /** Something that kept an action from happening; stays until the next message. */
        PROBLEM(false);

        private final boolean givesWayToReplay;

        Kind(boolean givesWayToReplay) {
            this.givesWayToReplay = givesWayToReplay;
        }

        /** Whether a new replay's message may replace a message of this kind. */
        boolean givesWayToReplay() {
            return givesWayToReplay;
        }
    }

    /** One message of the status line. Immutable. */
    record Message(Kind kind, String text) {
        Message {
            Objects.requireNonNull(kind, "kind");
            Objects.requireNonNull(text, "text");
        }
    }

    /** The run's fittest genome so far: its fitness and the generation that first reached it. Immutable. */
    record Best(double fitness, int generation) {
    }

    /**
     * A run evolving here. Immutable.
     *
     * @param running              the generation being evaluated
     * @param generations          how many generations the run has in all
     * @param paused               whether the run waits (or will wait) before its next generation
     * @param runningFinished      whether the running generation has finished (paused after it)
     * @param evaluationsPerSecond the latest generation's rate, or 0 before the first
     * @param best                 the best so far, or null before the first generation
     */
    record Progress(int running, int generations, boolean paused, boolean runningFinished,
                    double evaluationsPerSecond, Best best) {
    }

    static final Message READY = new Message(Kind.READY, "Ready. Press F5 to start evolving.");
    /** How the window names the action that continues a run cut short. */
    static final String CONTINUE_ACTION = "File > Continue run (Ctrl+Shift+R)";

    private StatusLine() {
    }

    static Message note(String text) {
        return new Message(Kind.NOTE, text);
    }

    static Message replaying(String caption) {
        return new Message(Kind.REPLAYING, "Replaying " + caption + ".");
    }

    /** The line: the running generation while a run evolves ({@code progress} not null), else the latest message. */
    static String format(Message latest, Progress progress) {
        if (progress == null) {
            return latest.text();
        }
        StringBuilder text = new StringBuilder();
        if (progress.paused()) {
            text.append(progress.runningFinished() ? "Paused after generation " : "Pausing after generation ")
                    .append(progress.running()).append('.');
        } else {
            text.append("Generation ").append(progress.running()).append(" (").append(progress.running() + 1)
                    .append(" of ").append(progress.generations()).append(").");
        }
        if (progress.evaluationsPerSecond() > 0) {
            text.append(String.format(Locale.ROOT, " %.1f evaluations/s.", progress.evaluationsPerSecond()));
        }
        text.append(best(progress.best()));
        return text.toString();
    }

    /**
     * How a run evolved here ended: failed, stopped or done, its best and its folder; a run cut
     * short ({@code continuable}) says how to continue it.
     */
    static Message ended(int finished, boolean stopped, String problem, Best best, Path folder, boolean continuable) {
        String where = " Files: " + folder + ".";
        String text;
        if (problem != null) {
            text = "Run failed: " + problem + "." + where;
        } else {
            text = (stopped ? "Stopped after " + finished + " generations." : "Done: " + finished + " generations.")
                    + best(best) + where;
        }
        if (continuable) {
            text += " " + CONTINUE_ACTION + " continues it.";
        }
        return new Message(problem != null ? Kind.PROBLEM : Kind.NOTE, text);
    }

    /** E.g. " Best so far 12.34 px, first reached in generation 5."; empty if none. */
    static String best(Best best) {
        return best == null ? "" : String.format(Locale.ROOT, " Best so far %.2f px, first reached in generation %d.",
                best.fitness(), best.generation());
    }
}
