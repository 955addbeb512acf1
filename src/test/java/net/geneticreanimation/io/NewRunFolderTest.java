package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The one rule for where a new run may be created, as a reason each interface words itself. */
class NewRunFolderTest {
    @TempDir
    Path temp;

    @Test
    void aMissingOrEmptyFolderOrOneWithALoneLockMayTakeANewRun() throws Exception {
        assertThat(RunFolder.whyNotNew(temp.resolve("missing"))).isEmpty();
        assertThat(RunFolder.whyNotNew(Files.createDirectory(temp.resolve("empty")))).isEmpty();
        Path left = Files.createDirectory(temp.resolve("left"));
        Files.writeString(left.resolve(RunFolder.LOCK), "");
        assertThat(RunFolder.whyNotNew(left)).isEmpty();
    }

    @Test
    void theStartOfARunThatNeverBeganIsNotTakenForANewOne() throws Exception {
        Path left = Files.createDirectory(temp.resolve("left"));
        Files.writeString(left.resolve(RunFolder.LOCK), "");
        Files.writeString(left.resolve(RunFolder.INITIAL_POPULATION), "");
        assertThat(RunFolder.whyNotNew(left)).contains(new RunFolder.NotNew(RunFolder.NotNew.Reason.STALE_START,
                RunFolder.INITIAL_POPULATION));
    }

    @Test
    void eachReasonANewRunIsRefusedIsAValue() throws Exception {
        Path file = Files.writeString(temp.resolve("file.txt"), "x");
        assertThat(RunFolder.whyNotNew(file)).map(RunFolder.NotNew::reason).contains(RunFolder.NotNew.Reason.NOT_A_FOLDER);
        Path run = Files.createDirectory(temp.resolve("run"));
        Files.writeString(run.resolve(RunFolder.SETTINGS), "");
        assertThat(RunFolder.whyNotNew(run)).map(RunFolder.NotNew::reason).contains(RunFolder.NotNew.Reason.HOLDS_A_RUN);
        Path mine = Files.createDirectory(temp.resolve("mine"));
        Files.writeString(mine.resolve("notes.txt"), "x");
        Files.writeString(mine.resolve("a.txt"), "x");
        assertThat(RunFolder.whyNotNew(mine)).contains(new RunFolder.NotNew(RunFolder.NotNew.Reason.HOLDS_OTHER_FILES,
                "a.txt"));
    }
}
