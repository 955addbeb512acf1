package net.geneticreanimation.sim;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.PopulationFile;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The bands by which a joint "moves like the original" (docs/model.md, "The joint against the
 * original"), checked on every fourth of the 200 random genomes that the 2009 program was
 * measured on ({@code reference/}): 50 worms, small enough for the suite. The full 200 are
 * measured with {@code replay reference/original-random200.txt --headless --all}.
 */
class OriginalBandsTest {
    private static final Path GENOMES = Path.of("reference", "original-random200.txt");
    private static final Path RESULTS = Path.of("reference", "original-random200-results.csv");
    private static final int EVERY = 4;
    private static final int LIFESPAN = 4000;

    private static final List<Integer> SUBSET = new ArrayList<>();
    private static final List<Double> ORIGINAL_FITNESS = new ArrayList<>();

    @BeforeAll
    static void readTheOriginalsResults() throws IOException {
        List<String> lines = Files.readAllLines(RESULTS);
        assertThat(lines.get(0)).startsWith("index,fitness,nan,");
        for (int i = 0; i < 200; i += EVERY) {
            SUBSET.add(i);
            String[] fields = lines.get(i + 1).split(",");
            assertThat(Integer.parseInt(fields[0])).isEqualTo(i);
            if (fields[2].equals("False")) {
                ORIGINAL_FITNESS.add(Double.parseDouble(fields[1]));
            }
        }
    }

    private static MotionSummary subset(JointKind joint) throws InputFileException {
        List<PopulationFile.Entry> entries = PopulationFile.read(GENOMES, Blueprint.ORIGINAL.genomeLength());
        PhysicsSettings physics = JointMechanismTest.physics(joint, SimulationFixtures.PHYSICS.gravity());
        List<Motion> motions = new ArrayList<>();
        for (int i : SUBSET) {
            motions.add(Motion.of(entries.get(i).genome(), physics, Blueprint.ORIGINAL, LIFESPAN));
        }
        return MotionSummary.of(motions);
    }

    private static double originalMedian() {
        return MotionSummary.percentile(ORIGINAL_FITNESS.stream().mapToDouble(Double::doubleValue).sorted().toArray(), 50);
    }

    @Test
    void theOriginalJointMovesLikeTheOriginalProgram() throws InputFileException {
        MotionSummary s = subset(JointKind.ORIGINAL);

        assertThat(s.failed()).as("failed worms").isZero();
        assertThat(s.fitnessMedian()).as("median fitness").isBetween(originalMedian() - 10, originalMedian() + 10);
        assertThat(s.movingShare()).as("share moving > 20 px").isBetween(0.03, 0.12);
        assertThat(s.settledAirborneMedian()).as("median airborne share after the start").isLessThanOrEqualTo(0.05);
        assertThat(s.jumpingShare()).as("share jumping >= 20 px").isLessThanOrEqualTo(0.05);
        assertThat(s.rollingShare()).as("share rolling").isBetween(0.005, 0.06);
    }

    @Test
    void theServoFliesUnlikeTheOriginalProgram() throws InputFileException {
        MotionSummary s = subset(JointKind.SERVO);

        assertThat(s.settledAirborneMedian()).as("median airborne share after the start").isGreaterThan(0.3);
        assertThat(s.jumpingShare()).as("share jumping >= 20 px").isGreaterThan(0.5);
    }
}
