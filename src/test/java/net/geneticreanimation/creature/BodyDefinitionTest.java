package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import net.geneticreanimation.creature.BodyDefinition.AngleLimits;
import net.geneticreanimation.creature.BodyDefinition.Joint;
import net.geneticreanimation.creature.BodyDefinition.Part;
import net.geneticreanimation.creature.BodyDefinition.Problem;
import net.geneticreanimation.creature.BodyDefinition.Problem.Element;
import net.geneticreanimation.io.BodyFile;
import net.geneticreanimation.testing.TestBodies;
import org.junit.jupiter.api.Test;

/** Each of a body's checks fires, on the element it names; every drive can be forced onto a body. */
class BodyDefinitionTest {
    private static final Part A = part("a", -300, 170);
    private static final Part B = part("b", -270, 170);
    private static final Joint J = joint("j", 0, 1, -285, 170);

    private static Part part(String name, double x, double y) {
        return new Part(name, 20, 10, x, y, 0, 1);
    }

    private static Joint joint(String name, int a, int b, double x, double y) {
        return new Joint(name, a, b, x, y, Optional.empty(), Optional.empty());
    }

    private static Joint limited(JointKind drive, double lower, double upper) {
        return new Joint("j", 0, 1, -285, 170, Optional.ofNullable(drive), Optional.of(new AngleLimits(lower, upper)));
    }

    private static Problem problem(List<Part> parts, List<Joint> joints, int tracked) {
        Optional<Problem> problem = BodyDefinition.problem("b", parts, joints, tracked);
        assertThat(problem).as("a problem").isPresent();
        return problem.get();
    }

    private static void assertPart(Part bad, String message) {
        assertThat(problem(List.of(A, bad), List.of(J), 0)).isEqualTo(new Problem(Element.PART, 1, message));
    }

    private static void assertJoint(Joint bad, String message) {
        assertThat(problem(List.of(A, B), List.of(bad), 0)).isEqualTo(new Problem(Element.JOINT, 0, message));
    }

    @Test
    void twoPartsAndAJointInTheirGapAreABody() {
        assertThat(BodyDefinition.problem("b", List.of(A, B), List.of(J), 1)).isEmpty();
        assertThat(new BodyDefinition("b", List.of(A, B), List.of(J), 1).mass()).isEqualTo(2);
    }

    @Test
    void partChecksFire() {
        assertPart(new Part("2b", 20, 10, -270, 170, 0, 1), "'2b' is no name: a letter, then up to 39 letters, digits, - or _");
        assertPart(part("a", -270, 170), "a second part called a");
        assertPart(new Part("b", 0, 10, -270, 170, 0, 1), "part b: width and height must be in 1..400 px, were 0 and 10");
        assertPart(new Part("b", 20, -1, -270, 170, 0, 1), "part b: width and height must be in 1..400 px, were 20 and -1");
        assertPart(new Part("b", 401, 10, -270, 170, 0, 1), "part b: width and height must be in 1..400 px, were 401 and 10");
        assertPart(new Part("b", 20, 10, Double.NaN, 170, 0, 1), "part b: its position must be finite");
        assertPart(new Part("b", 20, 10, -270, 170, -Math.PI, 1), "part b: angle must be in (-pi, pi] radians, was "
                + -Math.PI);
        assertPart(new Part("b", 20, 10, -270, 170, 0, 101), "part b: density must be in 0.01..100 (the worm's segments: 1),"
                + " was 101");
        assertPart(part("b", -270, 186), "part b reaches below the ground's top at y = 190 px");
        assertPart(part("b", -385, 150), "part b reaches into the wall, whose right face is at x = -390 px");
        assertPart(part("b", -285, 175), "part b overlaps part a at rest");
    }

    @Test
    void aRotatedPartOverlapsByItsOutlineNotItsBoundingBox() {
        // Down-right at 45 degrees, above a's top right corner (-290, 165): their bounding boxes overlap, they do not.
        Part clear = new Part("b", 30, 4, -282, 155, Math.PI / 4, 1);
        assertThat(BodyDefinition.overlap(A, clear)).isFalse();
        // Its centre is outside a, but its lower edge crosses a's top near the corner.
        Part crossing = new Part("b", 30, 4, -286, 168, Math.PI / 4, 1);
        assertThat(BodyDefinition.overlap(A, crossing)).isTrue();
        Part touching = part("b", -280, 170);
        assertThat(BodyDefinition.overlap(A, touching)).as("edges that touch do not overlap").isFalse();
    }

    @Test
    void jointChecksFire() {
        assertJoint(joint("j j", 0, 1, -285, 170), "'j j' is no name: a letter, then up to 39 letters, digits, - or _");
        assertJoint(joint("j", 0, 2, -285, 170), "joint j joins a part that does not exist");
        assertJoint(joint("j", 1, 1, -285, 170), "joint j joins part b to itself");
        assertJoint(joint("j", 0, 1, Double.POSITIVE_INFINITY, 170), "joint j: its point must be finite");
        assertJoint(joint("j", 0, 1, -289.5, 170), "joint j: its point (-289.5, 170) must lie in the gap between a and b,"
                + " at least 1 px outside both; it is 0.5 px from a");
        assertJoint(limited(JointKind.SERVO, -1, 4), "joint j: angle limits must be in (-pi, pi] radians, was 4");
        assertJoint(limited(JointKind.SERVO, 1, -1), "joint j: the lower angle limit must be below the upper");
        assertJoint(limited(JointKind.SERVO, 0.5, 1), "joint j: the angle limits must hold the start, 0");
        assertJoint(limited(JointKind.MUSCLE, -1, 1), "joint j: angle limits need a drive that has them on the same line"
                + " (servo, revolute-spring)");
        assertJoint(limited(null, -1, 1), "joint j: angle limits need a drive that has them on the same line"
                + " (servo, revolute-spring)");
        assertThat(problem(List.of(A, part("b", -240, 170)), List.of(joint("j", 0, 1, -270, 170)), 0))
                .isEqualTo(new Problem(Element.JOINT, 0, "joint j: the gap it bridges, 40 px from a to b, must be at most"
                        + " 20 px"));
    }

    @Test
    void theJointsMustFormOneTree() {
        Part c = part("c", -240, 170);
        assertThat(problem(List.of(A, B, c), List.of(J), 0)).isEqualTo(new Problem(Element.PART, 2,
                "part c is not joined to part a: the parts must be one body"));
        assertThat(problem(List.of(A, B), List.of(J, joint("k", 1, 0, -285, 170)), 0)).isEqualTo(new Problem(Element.JOINT,
                1, "joint k joins the same two parts as joint j"));
        assertThat(problem(List.of(A, B), List.of(J, joint("j", 0, 1, -285, 170)), 0)).isEqualTo(new Problem(Element.JOINT,
                1, "a second joint called j"));
        Part above = part("c", -285, 150);
        List<Joint> loop = List.of(J, joint("k", 1, 2, -275, 157), joint("l", 2, 0, -295, 157));
        assertThat(problem(List.of(A, B, above), loop, 0)).isEqualTo(new Problem(Element.JOINT, 2,
                "joint l closes a loop: c and a are already joined (the joints must form a tree)"));
    }

    @Test
    void sizeAndTrackedChecksFire() {
        assertThat(problem(List.of(A), List.of(), 0)).isEqualTo(new Problem(Element.BODY, 0,
                "a body needs at least 2 parts, has 1"));
        List<Part> seventeen = new ArrayList<>();
        for (int i = 0; i < 17; i++) {
            seventeen.add(part("s" + i, -360 + 30 * i, 170));
        }
        assertThat(problem(seventeen, List.of(), 0).element()).isEqualTo(Element.PART);
        assertThat(problem(seventeen, List.of(), 0).index()).isEqualTo(BodyDefinition.MAX_PARTS);
        assertThat(problem(List.of(A, B), List.of(J), 2)).isEqualTo(new Problem(Element.TRACK, 0,
                "the tracked part must be one of the parts"));
        assertThatThrownBy(() -> new BodyDefinition("b", List.of(A, B), List.of(J), -1))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("the tracked part must be one of the parts");
    }

    @Test
    void everyJointCanBeForcedToADriveWithItsLimitsKeptOnlyWhereTheDriveHasThem() throws Exception {
        BodyDefinition quadruped = BodyFile.read(TestBodies.path("test-quadruped"));
        assertThat(quadruped.joint(0).drive()).contains(JointKind.SERVO);
        assertThat(quadruped.joint(1).drive()).isEmpty();

        for (JointKind kind : JointKind.values()) {
            BodyDefinition forced = quadruped.withEveryDrive(kind);
            assertThat(forced.parts()).isEqualTo(quadruped.parts());
            assertThat(forced.tracked()).isEqualTo(quadruped.tracked());
            assertThat(forced.joints()).allSatisfy(j -> assertThat(j.drive()).contains(kind));
            assertThat(forced.joint(0).limits()).isEqualTo(kind.hasLimits() ? quadruped.joint(0).limits()
                    : Optional.empty());
            assertThat(forced.joint(1).limits()).isEmpty();
            // The run's joint no longer matters: every joint names its own.
            assertThat(forced.outputs(JointKind.ORIGINAL)).isEqualTo(8 * kind.outputsPerGap());
        }
        assertThat(quadruped.outputs(JointKind.MUSCLE)).as("the hips stay servos").isEqualTo(4 + 4 * 2);
    }

    @Test
    void theWormIsTheChainAndMessagesCallItAWorm() {
        assertThat(BodyDefinition.chain(5)).isEqualTo(BodyDefinition.WORM);
        assertThat(BodyDefinition.chain(7).isWorm()).isTrue();
        assertThat(BodyDefinition.chain(7).plural()).isEqualTo("worms");
        assertThat(BodyDefinition.chain(7).named("snake").isWorm()).isFalse();
        assertThat(BodyDefinition.chain(7).named("snake").plural()).isEqualTo("animals");
        assertThat(BodyDefinition.WORM.withEveryDrive(JointKind.SERVO).isWorm()).as("its joints name a drive").isFalse();
    }

    @Test
    void theOriginalWormHasFiveSegmentsFourJointsAndItsFrontTracked() {
        assertThat(BodyDefinition.WORM.partCount()).isEqualTo(5);
        assertThat(BodyDefinition.WORM.jointCount()).isEqualTo(4);
        assertThat(BodyDefinition.WORM.tracked()).isEqualTo(4);
        assertThat(BodyDefinition.WORM.lengthPx()).as("4 spacings and a segment").isEqualTo(140);
        assertThat(BodyDefinition.WORM.mass()).isEqualTo(5);
    }

    @Test
    void theWormsSegmentsStartASpacingApartFromTheFirst() {
        assertThat(BodyDefinition.segmentXPx(0)).isEqualTo(BodyDefinition.FIRST_SEGMENT_X_PX);
        assertThat(BodyDefinition.segmentXPx(3) - BodyDefinition.segmentXPx(2)).isEqualTo(BodyDefinition.SEGMENT_SPACING_PX);
        // The gap between neighbours is the spacing less a segment: the original's 10 px.
        assertThat(BodyDefinition.SEGMENT_SPACING_PX - BodyDefinition.SEGMENT_WIDTH_PX).isEqualTo(10);
        BodyDefinition longest = BodyDefinition.chain(BodyDefinition.MAX_SEGMENTS);
        assertThat(longest.lengthPx()).isEqualTo(BodyDefinition.segmentXPx(BodyDefinition.MAX_SEGMENTS - 1)
                - BodyDefinition.segmentXPx(0) + BodyDefinition.SEGMENT_WIDTH_PX);
        for (int i = 0; i < longest.partCount(); i++) {
            assertThat(longest.part(i).xPx()).isEqualTo(BodyDefinition.segmentXPx(i));
            assertThat(longest.part(i).yPx()).isEqualTo(BodyDefinition.WORM_Y_PX);
        }
    }

    @Test
    void aWormOfFewerThanTwoOrMoreThanTwelveSegmentsIsRefused() {
        assertThatThrownBy(() -> BodyDefinition.chain(1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("segments must be in 2..12, was 1");
        assertThatThrownBy(() -> BodyDefinition.chain(13)).isInstanceOf(IllegalArgumentException.class);
        assertThat(BodyDefinition.chain(2).jointCount()).isEqualTo(1);
    }
}
