package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.IntStream;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.PopulationFile;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The bands by which a joint "moves like the original" (docs/results.md, "Moving like the
 * original: the joints"), checked on the 200 random genomes that the 2009 program was measured on
 * ({@code reference/}), as {@code replay reference/original-random200.txt --headless --all}
 * measures them. A subset is too small: 9 of the 200 move more than 20 px, none of every fourth.
 */
class OriginalBandsTest {
    private static final Path GENOMES = Path.of("reference", "original-random200.txt");
    private static final Path RESULTS = Path.of("reference", "original-random200-results.csv");
    private static final int LIFESPAN = 4000;
    /** The 2009 program's worms, the first 20 genomes after step 300: 6.1 % of joint-steps bent past 2.6 rad. */
    private static final double ORIGINAL_FOLDED_SHARE = 0.061;
    private static final int FOLDING_GENOMES = 20;

    private static final List<Double> ORIGINAL_FITNESS = new ArrayList<>();

    @BeforeAll
    static void readTheOriginalsResults() throws IOException {
        List<String> lines = Files.readAllLines(RESULTS);
        assertThat(lines.get(0)).startsWith("index,fitness,nan,");
        for (int i = 0; i < 200; i++) {
            String[] fields = lines.get(i + 1).split(",");
            assertThat(Integer.parseInt(fields[0])).isEqualTo(i);
            if (fields[2].equals("False")) {
                ORIGINAL_FITNESS.add(Double.parseDouble(fields[1]));
            }
        }
    }

    /** Every {@code every}-th of the 200 genomes with {@code joint}, simulated on all cores, summed up in order. */
    private static MotionSummary genomes(JointKind joint, int every) throws InputFileException {
        List<PopulationFile.Entry> entries = PopulationFile.read(GENOMES, Blueprint.ORIGINAL.genomeLength());
        PhysicsSettings physics = JointMechanismTest.physics(joint, SimulationFixtures.PHYSICS.gravity());
        return MotionSummary.of(IntStream.range(0, entries.size() / every).parallel()
                .mapToObj(i -> Motion.of(entries.get(i * every).genome(), physics,
                        Blueprint.ORIGINAL.forJoint(physics.joint()), LIFESPAN))
                .toList());
    }

    private static double originalMedian() {
        return MotionSummary.percentile(ORIGINAL_FITNESS.stream().mapToDouble(Double::doubleValue).sorted().toArray(), 50);
    }

    @Test
    void theOriginalJointMovesLikeTheOriginalProgram() throws InputFileException {
        MotionSummary s = genomes(JointKind.ORIGINAL, 1);

        assertThat(s.failed()).as("failed worms").isZero();
        assertThat(s.fitnessMedian()).as("median fitness").isBetween(originalMedian() - 10, originalMedian() + 10);
        assertThat(s.movingShare()).as("share moving > 20 px").isBetween(0.03, 0.12);
        assertThat(s.settledAirborneMedian()).as("median airborne share after the start").isLessThanOrEqualTo(0.05);
        assertThat(s.jumpingShare()).as("share jumping >= 20 px").isLessThanOrEqualTo(0.05);
        assertThat(s.rollingShare()).as("share rolling").isBetween(0.005, 0.06);
    }

    /** How the first 20 of the 200 genomes fold their gaps after the start, under {@code model}. */
    private static MotionSummary folding(ModelVersion model) throws InputFileException {
        List<PopulationFile.Entry> entries = PopulationFile.read(GENOMES, Blueprint.ORIGINAL.genomeLength());
        PhysicsSettings physics = SimulationFixtures.PHYSICS.withJoint(JointKind.ORIGINAL).withModel(model);
        List<Motion> motions = new ArrayList<>();
        for (int i = 0; i < FOLDING_GENOMES; i++) {
            motions.add(Motion.of(entries.get(i).genome(), physics, Blueprint.ORIGINAL, LIFESPAN));
        }
        return MotionSummary.of(motions);
    }

    @Test
    void theNewestModelsGapsFoldFlatAsTheOriginalProgramsDo() throws InputFileException {
        MotionSummary s = folding(ModelVersion.NEWEST);

        assertThat(s.largestBend()).as("largest bend, rad").isGreaterThanOrEqualTo(3.0);
        assertThat(s.foldedShare()).as("share of joint-steps bent past 2.6 rad")
                .isBetween(ORIGINAL_FOLDED_SHARE / 3, ORIGINAL_FOLDED_SHARE * 3);
    }

    @Test
    void modelOnesSkinKeepsItsGapsFromFoldingFlat() throws InputFileException {
        MotionSummary s = folding(ModelVersion.V1);

        assertThat(s.largestBend()).as("largest bend, rad").isLessThan(Gait.FOLDED_BEND);
        assertThat(s.foldedShare()).as("share of joint-steps bent past 2.6 rad").isZero();
    }

    @Test
    void theServoFliesUnlikeTheOriginalProgram() throws InputFileException {
        MotionSummary s = genomes(JointKind.SERVO, 4);

        assertThat(s.settledAirborneMedian()).as("median airborne share after the start").isGreaterThan(0.3);
        assertThat(s.jumpingShare()).as("share jumping >= 20 px").isGreaterThan(0.5);
    }
}
