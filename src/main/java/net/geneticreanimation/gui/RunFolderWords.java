package net.geneticreanimation.gui;

import java.nio.file.Path;
import net.geneticreanimation.io.RunFolder;

/** {@link RunFolder}'s reasons, in the window's words. Stateless. */
final class RunFolderWords {
    private RunFolderWords() {
    }

    /**
     * Why a new run must not write into {@code directory} ({@link RunFolder#whyNotNew}, in the
     * window's words), or null: only a new or empty folder will do.
     */
    static String whyNotNew(Path directory) {
        return RunFolder.whyNotNew(directory).map(notNew -> directory + ": " + switch (notNew.reason()) {
            case EMPTY_PATH -> "is no folder; choose a new or empty run folder";
            case DANGLING_LINK -> "is a link that leads nowhere; choose a new or empty run folder";
            case NOT_A_FOLDER -> "is a file, not a folder; choose a new or empty run folder";
            case STALE_START -> "holds the start of a run that never began (" + notNew.detail() + " without its"
                    + " settings); remove it, or choose a new or empty run folder";
            case HOLDS_A_RUN -> "already holds a run; choose a new or empty run folder, or open that run"
                    + " (File > Open run) to look at it or continue it";
            case HOLDS_OTHER_FILES -> "is not empty (" + notNew.detail() + " is there) and is not a run folder;"
                    + " a new run needs a new or empty folder, so that it never writes among other files";
            case UNREADABLE -> "cannot read the folder: " + notNew.detail();
        }).orElse(null);
    }

    /**
     * Why the run folder {@code folder} cannot be written now, or null. It is claimed and let go
     * at once, so that a folder another process writes changes nothing here; a run claims it
     * again for as long as it writes.
     */
    static String whyNotClaimed(RunFolder folder) {
        try {
            net.geneticreanimation.io.RunClaim.take(folder).close();
            return null;
        } catch (net.geneticreanimation.io.RunClaim.Busy e) {
            return e.getMessage();
        } catch (java.io.IOException e) {
            return "cannot write the run folder: " + e.getMessage();
        }
    }
}
