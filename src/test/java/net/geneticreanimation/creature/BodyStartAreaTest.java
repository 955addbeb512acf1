package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Optional;
import net.geneticreanimation.creature.BodyDefinition.Joint;
import net.geneticreanimation.creature.BodyDefinition.Part;
import org.junit.jupiter.api.Test;

/** A body starts inside the arena's start area, whose bounds a refusal names. */
class BodyStartAreaTest {
    private static Optional<BodyDefinition.Problem> twoPartsAt(double x, double y) {
        return BodyDefinition.problem("b", List.of(new Part("a", 20, 10, x, y, 0, 1),
                new Part("b", 20, 10, x + 30, y, 0, 1)), List.of(new Joint("j", 0, 1, x + 15, y, Optional.empty(),
                Optional.empty())), 1);
    }

    @Test
    void aBodyAtTheAreasFarEdgesIsABody() {
        double right = BodyDefinition.WALL_FACE_X_PX + BodyDefinition.START_AREA_WIDTH_PX;
        double top = BodyDefinition.GROUND_TOP_Y_PX - BodyDefinition.START_AREA_HEIGHT_PX;

        assertThat(twoPartsAt(right - 40, 170)).isEmpty();
        assertThat(twoPartsAt(-300, top + 5)).isEmpty();
    }

    @Test
    void aPartPastTheAreaIsRefusedNamingItsBounds() {
        String bounds = "lies outside the arena's start area: every part must lie within x = -390..19610 px (the"
                + " wall's face and right of it) and y = -9810..190 px (above the ground's top)";

        assertThat(twoPartsAt(19_600, 170).orElseThrow().message()).isEqualTo("part b at x = 19630, y = 170 px "
                + bounds);
        assertThat(twoPartsAt(1e15, 170).orElseThrow().message()).isEqualTo("part a at x = 1.0E15, y = 170 px "
                + bounds);
        assertThat(twoPartsAt(-300, -1e300).orElseThrow().message()).isEqualTo("part a at x = -300, y = -1.0E300 px "
                + bounds);
        assertThat(twoPartsAt(-300, -9806).orElseThrow().message()).startsWith("part a at x = -300, y = -9806 px");
    }

    @Test
    void theLargestBodyFitsTheArea() {
        // Sixteen parts of the largest side in a row, grown by half: the area is wider than they are.
        double row = BodyDefinition.MAX_PARTS * (1.5 * BodyDefinition.MAX_SIDE_PX + BodyDefinition.MAX_GAP_PX);
        assertThat(row).isLessThan(BodyDefinition.START_AREA_WIDTH_PX);
        assertThat(1.5 * BodyDefinition.MAX_SIDE_PX * BodyDefinition.MAX_PARTS)
                .isLessThan(BodyDefinition.START_AREA_HEIGHT_PX);
    }
}
