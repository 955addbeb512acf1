package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunHistory;
import net.geneticreanimation.io.SavedGenome;
import net.geneticreanimation.testing.SmallRuns;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The window's model on the test's thread, with no display: real run folders and real
 * replays, a run whose reports the test hands over itself, a replay clock stepped by hand.
 */
class ViewerModelTest {
    /** Two complete runs of other seeds and worm lengths: 3 generations of 4 worms, 150 steps each. */
    @TempDir
    static Path runs;
    private static RunHistory five;
    private static RunHistory seven;
    private static Path genomeFile;

    @TempDir
    Path temp;
    private HandSteppedModel hand;
    private ViewerModel model;

    @BeforeAll
    static void evolveTwoRuns() throws Exception {
        RunConfig small = SmallRuns.config(3, 4, 150, 11);
        five = RunHistory.read(SmallRuns.run(small, runs.resolve("five")));
        RunConfig longer = new RunConfig(3, 12, 150, small.ga(), small.physics(), small.blueprint().withBody(net.geneticreanimation.creature.BodyDefinition.chain(7)));
        seven = RunHistory.read(SmallRuns.run(longer, runs.resolve("seven")));
        genomeFile = runs.resolve("seven").resolve("best-2.txt");
    }

    @BeforeEach
    void newModel() {
        hand = new HandSteppedModel();
        model = hand.model;
    }

    @Test
    void aNewRunReplacesTheReplayOfAGenerationClickedInTheRunBefore() throws Exception {
        model.open(seven);
        model.chooseGeneration(1);
        assertThat(model.followsNewest()).isFalse();
        RunIdentity before = model.runIdentity();

        model.startRun(five.config(), 1, temp.resolve("new"));

        assertThat(model.runIdentity()).isNotEqualTo(before);
        assertThat(model.replayed()).as("nothing of the run before is replayed").isNull();
        assertThat(model.player().track()).isNull();
        assertThat(model.followsNewest()).as("the new run is followed").isTrue();
        Generation first = five.generations().get(0);
        hand.run.generationStarted(0, 4);
        hand.run.generationDone(first, 100, List.of());
        assertThat(model.replayed().run()).isEqualTo(model.runIdentity());
        assertThat(model.replayed().genome()).isEqualTo(first.best().genome());
        assertThat(model.replayed().caption()).isEqualTo("new: generation 0, best");
        assertThat(model.player().track().genome().length()).isEqualTo(five.config().genomeLength());
    }

    @Test
    void openingARunReplacesTheReplayOfTheRunBefore() {
        model.open(seven);
        model.chooseGeneration(1);

        model.open(five);

        assertThat(model.replayed().run()).isEqualTo(model.runIdentity());
        assertThat(model.replayed().genome()).isEqualTo(five.generations().get(2).best().genome());
        assertThat(model.replayed().caption()).isEqualTo("five: generation 2, best");
        assertThat(model.followsNewest()).isTrue();
        assertThat(model.replayedGeneration()).isEqualTo(2);
    }

    @Test
    void openingTheSameFolderAgainIsAnotherRunShown() {
        model.open(five);
        RunIdentity first = model.runIdentity();
        model.open(five);
        assertThat(model.runIdentity()).isNotEqualTo(first);
        assertThat(model.replayed().run()).isEqualTo(model.runIdentity());
    }

    @Test
    void openingAGenomeReplacesTheSettingsListAndChartOfTheRunShown() throws Exception {
        model.open(five);
        SavedGenome saved = SavedGenome.load(genomeFile, Optional.empty(), Optional.empty());
        Replayable chosen = Replayable.of(saved);

        model.openGenome(chosen, "Replaying it.");

        assertThat(model.generations()).as("no list, no chart").isEmpty();
        assertThat(model.runConfig()).isEqualTo(saved.config());
        assertThat(model.runDirectory()).isNull();
        assertThat(model.replayed()).isSameAs(chosen);
        assertThat(model.replayedGeneration()).isEqualTo(-1);
        assertThat(model.player().track().genome()).isEqualTo(saved.genome());
        assertThat(model.status()).isEqualTo("Replaying it.");
    }

    @Test
    void aGenomeIsNotOpenedWhileARunGoes() throws Exception {
        model.startRun(five.config(), 1, temp.resolve("new"));
        SavedGenome saved = SavedGenome.load(genomeFile, Optional.empty(), Optional.empty());

        model.openGenome(Replayable.of(saved), "Replaying it.");

        assertThat(hand.problems).containsExactly("Cannot open: a run is going; stop it first");
        assertThat(model.runConfig()).isEqualTo(five.config());
    }

    @Test
    void noOtherRunStartsOrOpensWhileARunGoes() {
        model.startRun(five.config(), 1, temp.resolve("a"));
        model.startRun(five.config(), 1, temp.resolve("b"));
        model.open(seven);
        assertThat(hand.problems).containsExactly("Cannot start: a run is going; stop it first",
                "Cannot open: a run is going; stop it first");
        assertThat(model.runDirectory()).isEqualTo(temp.resolve("a"));
        assertThat(temp.resolve("b")).doesNotExist();
    }

    @Test
    void followingNeverMovesUnderAHeldPointer() {
        model.startRun(five.config(), 1, temp.resolve("new"));
        hand.run.generationDone(five.generations().get(0), 100, List.of());
        assertThat(model.replayedGeneration()).isZero();
        model.setHeld(true);

        hand.playToEnd(1000);
        assertThat(model.player().atEnd()).isTrue();
        hand.run.generationDone(five.generations().get(1), 100, List.of());
        hand.run.generationDone(five.generations().get(2), 100, List.of());
        assertThat(model.replayedGeneration()).as("held: still generation 0").isZero();

        model.setHeld(false);
        assertThat(model.replayedGeneration()).as("let go: the newest").isEqualTo(2);
    }

    @Test
    void aReplayPlayingIsNotCutShortByANewerGeneration() {
        model.startRun(five.config(), 1, temp.resolve("new"));
        hand.run.generationDone(five.generations().get(0), 100, List.of());
        hand.tick();
        hand.run.generationDone(five.generations().get(1), 100, List.of());
        assertThat(model.replayedGeneration()).isZero();
        hand.playToEnd(1000);
        assertThat(model.replayedGeneration()).as("at its end, the newest follows").isEqualTo(1);
    }

    @Test
    void theWholeGenerationIsReplayedOnlyBesideAGenerationOfTheRunShown() throws Exception {
        model.setShown(View.WHOLE_GENERATION, true);
        model.open(five);
        assertThat(model.player().companions()).isEqualTo(3);
        SavedGenome saved = SavedGenome.load(genomeFile, Optional.empty(), Optional.empty());
        model.openGenome(Replayable.of(saved), "Replaying it.");
        assertThat(model.player().companions()).isZero();
    }

    @Test
    void aStoppedRunSaysHowToContinueItAndContinueNeedsNoFolderChosen() {
        model.startRun(five.config(), 1, temp.resolve("new"));
        hand.run.generationDone(five.generations().get(0), 100, List.of());
        model.stop();
        assertThat(hand.stopped()).isTrue();
        hand.run.ended(five.generations().get(0), true, null);

        assertThat(model.status()).startsWith("Stopped after 1 generations.")
                .endsWith(StatusLine.CONTINUE_ACTION + " continues it.");
        assertThat(model.continuableFolder()).contains(temp.resolve("new"));
    }

    @Test
    void aFinishedRunOffersNothingToContinue() {
        model.startRun(five.config(), 1, temp.resolve("new"));
        for (Generation generation : five.generations()) {
            hand.run.generationDone(generation, 100, List.of());
        }
        hand.run.ended(five.generations().get(2), false, null);
        assertThat(model.status()).doesNotContain("Continue");
        assertThat(model.continuableFolder()).isEmpty();
    }

    @Test
    void theNewsOfAnOpenedRunStaysWhileItsGenerationsAreReplayed() {
        model.open(five);
        String opened = model.status();
        assertThat(opened).startsWith("Opened ").endsWith("five: complete, 3 generations.");
        model.chooseGeneration(0);
        assertThat(model.status()).isEqualTo(opened);
        assertThat(model.message().kind()).isEqualTo(StatusLine.Kind.NOTE);
    }

    @Test
    void aNewRunIsRefusedAFolderOfOtherFilesInTheWindowsWords() throws Exception {
        Path mine = java.nio.file.Files.createDirectory(temp.resolve("mine"));
        java.nio.file.Files.writeString(mine.resolve("notes.txt"), "mine");

        model.startRun(five.config(), 1, mine);

        assertThat(hand.problems).containsExactly("Cannot start: " + mine + ": is not empty (notes.txt is there) and is"
                + " not a run folder; a new run needs a new or empty folder, so that it never writes among other files");
        assertThat(model.busy()).isFalse();
    }
}
