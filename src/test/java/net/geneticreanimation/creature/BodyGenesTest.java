package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.SplittableRandom;
import net.geneticreanimation.io.BodyFile;
import org.junit.jupiter.api.Test;

/** What body genes make of a starting body: its shape within the stated bounds, and always a valid body. */
class BodyGenesTest {
    private static double[] genes(BodyGenes genes, double value) {
        double[] all = new double[genes.count()];
        java.util.Arrays.fill(all, value);
        return all;
    }

    @Test
    void aGenomeCarriesTwoGenesPerPartAndOnePerJoint() {
        assertThat(new BodyGenes(BodyDefinition.WORM).count()).isEqualTo(2 * 5 + 4);
        assertThat(new BodyGenes(BodyFile.shipped("quadruped")).count()).isEqualTo(2 * 9 + 8);
    }

    @Test
    void genesOfZeroGiveTheStartingBody() {
        for (String name : BodyFile.SHIPPED) {
            BodyDefinition start = BodyFile.shipped(name);
            BodyGenes genes = new BodyGenes(start);
            BodyDefinition body = genes.express(genes(genes, 0), 0);
            for (int i = 0; i < start.partCount(); i++) {
                assertThat(body.part(i).widthPx()).as(name).isEqualTo(start.part(i).widthPx());
                assertThat(body.part(i).heightPx()).as(name).isEqualTo(start.part(i).heightPx());
                assertThat(body.part(i).xPx()).as(name).isCloseTo(start.part(i).xPx(), within(1e-9));
                assertThat(body.part(i).yPx()).as(name).isCloseTo(start.part(i).yPx(), within(1e-9));
            }
        }
    }

    @Test
    void aWormOfLongerSegmentsKeepsItsGapsAndItsRearEnd() {
        BodyGenes genes = new BodyGenes(BodyDefinition.WORM);
        double[] all = new double[genes.count()];
        for (int i = 0; i < 5; i++) {
            all[2 * i] = 1; // every segment one and a half times as long, as thick as before
        }
        BodyDefinition body = genes.express(all, 0);
        assertThat(genes.effect(all, 0)).isEqualTo(1.0);
        for (int i = 0; i < 5; i++) {
            assertThat(body.part(i).widthPx()).isEqualTo(30.0);
            assertThat(body.part(i).heightPx()).isEqualTo(10.0);
        }
        for (int j = 0; j < 4; j++) {
            assertThat(body.gapLengthPx(j, new Pose(xs(body), ys(body), new double[5]))).isCloseTo(10, within(1e-9));
        }
        assertThat(body.leftmostPx()).isCloseTo(BodyDefinition.WORM.leftmostPx(), within(1e-9));
        assertThat(body.lengthPx()).isCloseTo(5 * 30 + 4 * 10, within(1e-9));
    }

    @Test
    void aJointGeneSlidesTheJointAlongTheSegmentsEnd() {
        BodyGenes genes = new BodyGenes(BodyDefinition.WORM);
        double[] all = new double[genes.count()];
        all[2 * 5] = 1; // joint 0 up (y down: half of the end's half height, 2.5 px)
        BodyDefinition body = genes.express(all, 0);
        BodyDefinition.Joint joint = body.joint(0);
        assertThat(joint.yPx() - body.part(0).yPx()).isCloseTo(BodyGenes.SLIDE_RANGE * 5, within(1e-9));
        assertThat(body.part(1).yPx() - body.part(0).yPx()).isCloseTo(BodyGenes.SLIDE_RANGE * 5, within(1e-9));
    }

    @Test
    void everyGeneVectorMakesAValidBodyOfEveryShippedAnimal() {
        SplittableRandom random = new SplittableRandom(7);
        for (String name : BodyFile.SHIPPED) {
            BodyDefinition start = BodyFile.shipped(name);
            BodyGenes genes = new BodyGenes(start);
            int repaired = 0;
            for (int k = 0; k < 300; k++) {
                double[] all = new double[genes.count()];
                for (int g = 0; g < all.length; g++) {
                    all[g] = k % 3 == 0 ? (random.nextBoolean() ? 1 : -1) : random.nextDouble(-1, 1);
                }
                BodyDefinition body = genes.express(all, 0);
                assertThat(BodyDefinition.problem(body.name(), body.parts(), body.joints(), body.tracked()))
                        .as("%s, genes %s", name, java.util.Arrays.toString(all)).isEmpty();
                assertThat(genes.express(all, 0)).as("the same genes, the same body").isEqualTo(body);
                if (genes.effect(all, 0) < 1) {
                    repaired++;
                }
                for (int i = 0; i < start.partCount(); i++) {
                    double share = body.part(i).widthPx() / start.part(i).widthPx();
                    assertThat(share).isBetween(1 - BodyGenes.SIZE_RANGE - 1e-12, 1 + BodyGenes.SIZE_RANGE + 1e-12);
                }
            }
            assertThat(repaired).as("%s: some bodies needed repair, not all", name).isLessThan(300);
        }
    }

    private static double[] xs(BodyDefinition body) {
        return body.parts().stream().mapToDouble(BodyDefinition.Part::xPx).toArray();
    }

    private static double[] ys(BodyDefinition body) {
        return body.parts().stream().mapToDouble(BodyDefinition.Part::yPx).toArray();
    }
}
