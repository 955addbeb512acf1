package net.geneticreanimation.gui;

import net.geneticreanimation.io.InputFileException;

/**
 * Problems put for a person rather than for a log: a file that fails right in its header is
 * most likely not a genome or population file at all, and saying so helps more than the
 * parser's account of its second line. Stateless and thread-safe.
 */
final class Problems {
    /** A population file's header is its first five lines: three comments, two sizes. */
    private static final int HEADER_LINES = 5;

    private Problems() {
    }

    /** The problem with a genome or population file, as a dialog says it. */
    static String forPerson(InputFileException e) {
        String problem = e.problem();
        if (e.line() >= 1 && e.line() <= HEADER_LINES && problem.startsWith("expected")) {
            return e.file() + " is not a genome or population file of this program or the original one (line "
                    + e.line() + ": " + problem + ")";
        }
        return e.getMessage();
    }
}
