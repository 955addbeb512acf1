package net.geneticreanimation.render;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.sim.ReplayFrame;
import net.geneticreanimation.testing.Pixels;
import net.geneticreanimation.testing.StraightWorm;
import org.junit.jupiter.api.Test;

/** A whole generation drawn at once: every worm, the others translucent, the best opaque. */
class WholeGenerationPaintingTest {
    private static final int WIDTH = 1600;
    private static final int HEIGHT = 250;
    private static final int POPULATION = 7;
    private static final double APART_PX = 200;

    private static ReplayFrame wormAt(double shiftXPx, double fitness) {
        return new ReplayFrame("", StraightWorm.poseAt(shiftXPx), BodyDefinition.segmentXPx(BodyDefinition.WORM.tracked()), 100, 100, fitness,
                false, true, fitness, 0.02);
    }

    /**
     * Columns of the image above the ground (where the distance scale's ticks are) holding
     * {@code colour}, grouped into runs: one run per worm drawn in it.
     */
    private static int wormsIn(BufferedImage image, Color colour) {
        int runs = 0;
        boolean inRun = false;
        int gap = 0;
        for (int x = 0; x < image.getWidth(); x++) {
            boolean found = false;
            for (int y = 0; y < HEIGHT - WorldPainter.GROUND_SHOWN_PX - 2 && !found; y++) {
                found = Pixels.near(image.getRGB(x, y), colour, 6);
            }
            if (found) {
                if (!inRun) {
                    runs++;
                }
                inRun = true;
                gap = 0;
            } else if (inRun && ++gap > 20) {
                inRun = false;
            }
        }
        return runs;
    }

    private static Color over(Color top, float alpha, Color below) {
        return new Color(Math.round(top.getRed() * alpha + below.getRed() * (1 - alpha)),
                Math.round(top.getGreen() * alpha + below.getGreen() * (1 - alpha)),
                Math.round(top.getBlue() * alpha + below.getBlue() * (1 - alpha)));
    }

    @Test
    void everyWormOfTheGenerationIsDrawnTheOthersTranslucentAndTheBestOpaque() {
        ReplayFrame best = wormAt(APART_PX * 3, 300);
        List<ReplayFrame> others = new ArrayList<>();
        for (int k = 0; k < POPULATION; k++) {
            if (k != 3) {
                others.add(wormAt(APART_PX * k, 100 * k));
            }
        }
        BufferedImage image = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        new WorldPainter().paint(g, WIDTH, HEIGHT, best, others);
        g.dispose();

        Color translucentOutline = over(WorldPainter.WORM_OUTLINE, WorldPainter.OTHERS_ALPHA, WorldPainter.BACKGROUND);
        assertThat(wormsIn(image, translucentOutline)).as("translucent worms").isEqualTo(POPULATION - 1);
        assertThat(wormsIn(image, WorldPainter.WORM_OUTLINE)).as("opaque worms").isEqualTo(1);
        assertThat(Pixels.count(image, WorldPainter.HIGHLIGHT, 10)).as("the best's label").isGreaterThan(10);
    }

    @Test
    void onlyTheFittestFewOthersAreLabelledOnePerGroupOfIdenticalWorms() {
        ReplayFrame best = wormAt(0, 500);
        List<ReplayFrame> others = new ArrayList<>();
        for (int k = 1; k <= 40; k++) {
            others.add(wormAt(APART_PX * k, k));
        }
        others.add(wormAt(APART_PX * 40, 40));
        WorldPainter.Crowd crowd = WorldPainter.Crowd.of(best, others);
        assertThat(crowd.labelled()).as("the fittest five, the clone of the fittest once").containsExactly(39, 38, 37,
                36, 35);
        assertThat(crowd.clonesOfBest()).isZero();
    }

    @Test
    void clonesOfTheBestAreCountedNotLabelled() {
        ReplayFrame best = wormAt(0, 500);
        List<ReplayFrame> others = new ArrayList<>();
        for (int k = 0; k < 9; k++) {
            others.add(wormAt(0, 500));
        }
        others.add(wormAt(APART_PX, 100));
        WorldPainter.Crowd crowd = WorldPainter.Crowd.of(best, others);
        assertThat(crowd.clonesOfBest()).isEqualTo(9);
        assertThat(crowd.labelled()).containsExactly(9);

        BufferedImage image = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        new WorldPainter().paint(g, WIDTH, HEIGHT, best, others);
        g.dispose();
        assertThat(Pixels.count(image, WorldPainter.HIGHLIGHT, 10)).as("the best's label names its clones")
                .isGreaterThan(Pixels.count(paintAlone(best, others.subList(9, 10)), WorldPainter.HIGHLIGHT, 10));
    }

    private static BufferedImage paintAlone(ReplayFrame best, List<ReplayFrame> others) {
        BufferedImage image = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        new WorldPainter().paint(g, WIDTH, HEIGHT, best, others);
        g.dispose();
        return image;
    }

    @Test
    void theJointABrainNodeDrivesIsRingedWhenAsked() {
        ReplayFrame worm = wormAt(0, 100);
        BufferedImage plain = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        BufferedImage ringed = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = plain.createGraphics();
        new WorldPainter().paint(g, WIDTH, HEIGHT, worm, List.of(), 0, 0, -1);
        g.dispose();
        g = ringed.createGraphics();
        new WorldPainter().paint(g, WIDTH, HEIGHT, worm, List.of(), 0, 0, 2);
        g.dispose();
        assertThat(Pixels.count(ringed, WorldPainter.HIGHLIGHT, 10) - Pixels.count(plain, WorldPainter.HIGHLIGHT, 10))
                .as("a ring in the highlight colour").isGreaterThan(30);
    }

    /** Overlapping others each keep their own outline: two overlapping worms show twice one worm's edges. */
    @Test
    void overlappingOthersEachShowTheirOwnOutline() {
        ReplayFrame best = wormAt(APART_PX * 4, 300);
        BufferedImage one = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = one.createGraphics();
        new WorldPainter().paint(g, WIDTH, HEIGHT, best, List.of(wormAt(APART_PX * 2, 10)));
        g.dispose();
        BufferedImage two = new BufferedImage(WIDTH, HEIGHT, BufferedImage.TYPE_INT_RGB);
        g = two.createGraphics();
        new WorldPainter().paint(g, WIDTH, HEIGHT, best, List.of(wormAt(APART_PX * 2, 10), wormAt(APART_PX * 2 + 7, 12)));
        g.dispose();

        int edgesOfOne = Pixels.count(one, WorldPainter.OTHERS_EDGE, 12);
        assertThat(edgesOfOne).as("one worm's outline").isGreaterThan(50);
        assertThat(Pixels.count(two, WorldPainter.OTHERS_EDGE, 12)).as("two overlapping worms' outlines")
                .isGreaterThan(edgesOfOne * 3 / 2);
    }
}
