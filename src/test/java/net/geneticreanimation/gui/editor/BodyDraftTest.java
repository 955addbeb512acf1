package net.geneticreanimation.gui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.creature.BodyDefinition.AngleLimits;
import net.geneticreanimation.creature.BodyDefinition.Problem;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.io.BodyFile;
import org.junit.jupiter.api.Test;

class BodyDraftTest {
    /** The docs' crawler, built command by command. */
    private static BodyDraft crawler() {
        return BodyDraft.empty("crawler")
                .addPart(20, 10, -330, 170)
                .addPart(30, 12, -295, 169)
                .addPart(20, 10, -260, 170)
                .addJoint(0, 1, -315, 170)
                .addJoint(1, 2, -275, 170);
    }

    @Test
    void aBodyBuiltByCommandsIsTheBodyFileWouldGive() {
        BodyDraft draft = crawler().renamePart(0, "tail").renamePart(1, "trunk").renamePart(2, "head")
                .densityOf(1, 2).renameJoint(0, "hip").renameJoint(1, "neck")
                .drive(1, Optional.of(JointKind.SERVO)).limits(1, Optional.of(new AngleLimits(-1.2, 1.2))).track(2);

        BodyDefinition body = draft.body().orElseThrow();

        assertThat(BodyFile.format(body)).isEqualTo("part tail 20 10 -330 170\npart trunk 30 12 -295 169 density 2\n"
                + "part head 20 10 -260 170\njoint hip tail trunk -315 170\n"
                + "joint neck trunk head -275 170 drive servo limits -1.2 1.2\ntrack head\n");
    }

    @Test
    void theFirstPartAddedIsTrackedAndNamesAreNew() {
        BodyDraft draft = crawler();

        assertThat(draft.tracked()).isZero();
        assertThat(draft.parts()).extracting(BodyDefinition.Part::name).containsExactly("p0", "p1", "p2");
        assertThat(draft.joints()).extracting(BodyDefinition.Joint::name).containsExactly("j0", "j1");
    }

    @Test
    void anEmptyBodyIsFlaggedInTheFilesWords() {
        assertThat(BodyDraft.empty("x").problem()).get().extracting(Problem::message)
                .isEqualTo("a body needs at least 2 parts, has 0");
    }

    @Test
    void anUnjoinedPartIsFlaggedWithHowManyJointsItNeeds() {
        BodyDraft draft = BodyDraft.empty("x").addPart(20, 10, -330, 170).addPart(20, 10, -300, 170);

        Problem problem = draft.problem().orElseThrow();

        assertThat(problem.element()).isEqualTo(Problem.Element.PART);
        assertThat(problem.index()).isEqualTo(1);
        assertThat(problem.message()).isEqualTo("part p1 is not joined to part p0: the parts must be one body; it has"
                + " 0 joints for 2 parts, needs 1");
    }

    @Test
    void anOverlapIsFlaggedOnThePartAtFault() {
        BodyDraft draft = crawler().placePart(2, -290, 170);

        assertThat(draft.problem()).contains(new Problem(Problem.Element.PART, 2, "part p2 overlaps part p1 at rest"));
    }

    @Test
    void aJointOutOfItsGapIsFlaggedOnTheJoint() {
        BodyDraft draft = crawler().placeJoint(0, -330, 170);

        Problem problem = draft.problem().orElseThrow();

        assertThat(problem.element()).isEqualTo(Problem.Element.JOINT);
        assertThat(problem.index()).isZero();
        assertThat(problem.message()).startsWith("joint j0: its point (-330, 170) must lie in the gap between p0 and p1");
    }

    @Test
    void movingASelectionMovesTheJointsBetweenItsParts() {
        BodyDraft moved = crawler().move(new Selection(List.of(1, 2), List.of()), 0, -5);

        assertThat(moved.parts().get(0).yPx()).isEqualTo(170);
        assertThat(moved.parts().get(1).yPx()).isEqualTo(164);
        assertThat(moved.joints().get(0).yPx()).isEqualTo(170);
        assertThat(moved.joints().get(1).yPx()).isEqualTo(165);
    }

    @Test
    void deletingAPartTakesItsJointsAndRenumbersTheRest() {
        BodyDraft draft = crawler().track(2).delete(Selection.part(0));

        assertThat(draft.parts()).extracting(BodyDefinition.Part::name).containsExactly("p1", "p2");
        assertThat(draft.joints()).hasSize(1);
        assertThat(draft.joints().get(0).partA()).isZero();
        assertThat(draft.joints().get(0).partB()).isEqualTo(1);
        assertThat(draft.tracked()).isEqualTo(1);
        assertThat(draft.body()).isPresent();
    }

    @Test
    void deletingTheTrackedPartLeavesNoneTracked() {
        BodyDraft draft = crawler().delete(Selection.part(0));

        assertThat(draft.tracked()).isEqualTo(-1);
        assertThat(draft.problem()).get().extracting(Problem::element).isEqualTo(Problem.Element.TRACK);
    }

    @Test
    void duplicatingCopiesThePartsAndTheJointsBetweenThem() {
        BodyDraft draft = crawler().duplicate(new Selection(List.of(1, 2), List.of()), 0, -40);

        assertThat(draft.parts()).extracting(BodyDefinition.Part::name).containsExactly("p0", "p1", "p2", "p1-2",
                "p2-2");
        assertThat(draft.parts().get(4).yPx()).isEqualTo(130);
        assertThat(draft.joints()).hasSize(3);
        assertThat(draft.joints().get(2).partA()).isEqualTo(3);
        assertThat(draft.joints().get(2).partB()).isEqualTo(4);
    }

    @Test
    void mirroringTheQuadrupedsRearLeftLegPutsALegWhereItsFrontRightOneStands() throws Exception {
        BodyDraft quadruped = BodyText.open(Path.of("config", "bodies", "quadruped.body"));
        // The torso and the rear left leg only: the legs' middle is the torso's.
        BodyDraft leg = quadruped.delete(new Selection(List.of(3, 4, 5, 6, 7, 8), List.of()));

        BodyDraft mirrored = leg.mirror(new Selection(List.of(1, 2), List.of()));

        assertThat(mirrored.parts().get(3)).isEqualTo(new BodyDefinition.Part("thigh-rr", 6, 16, -256, 161, 0, 1));
        assertThat(mirrored.parts().get(4)).isEqualTo(new BodyDefinition.Part("shin-rr", 6, 16, -256, 181, 0, 1));
        assertThat(mirrored.joints()).extracting(BodyDefinition.Joint::name).containsExactly("hip-rl", "knee-rl",
                "hip-rr", "knee-rr");
        assertThat(mirrored.joints().get(2)).isEqualTo(new BodyDefinition.Joint("hip-rr", 0, 3, -256, 151,
                Optional.of(JointKind.SERVO), Optional.of(new AngleLimits(-1, 1))));
        assertThat(mirrored.joints().get(3).partA()).isEqualTo(3);
        assertThat(mirrored.body()).isPresent();
    }

    @Test
    void mirroringTurnsAngleAndLimitsTheOtherWay() {
        BodyDraft draft = crawler().rotatePart(2, 0.3).limits(1, Optional.of(new AngleLimits(-0.5, 1)))
                .drive(1, Optional.of(JointKind.SERVO));

        BodyDraft mirrored = draft.mirror(Selection.part(2));

        assertThat(mirrored.parts().get(3).angle()).isEqualTo(-0.3);
        assertThat(mirrored.joints().get(2).limits()).contains(new AngleLimits(-1, 0.5));
    }

    @Test
    void aDriveWithoutLimitsDropsThem() {
        BodyDraft draft = crawler().drive(0, Optional.of(JointKind.SERVO))
                .limits(0, Optional.of(new AngleLimits(-1, 1))).drive(0, Optional.of(JointKind.MUSCLE));

        assertThat(draft.joints().get(0).limits()).isEmpty();
    }

    @Test
    void noCommandLeavesANegativeZero() {
        BodyDraft draft = crawler().rotatePart(0, -0.0).placePart(1, -0.0, 169).mirror(Selection.part(0));

        assertThat(Double.doubleToRawLongBits(draft.parts().get(0).angle())).isZero();
        assertThat(Double.doubleToRawLongBits(draft.parts().get(1).xPx())).isZero();
        assertThat(Double.doubleToRawLongBits(draft.parts().get(3).angle())).isZero();
    }
}
