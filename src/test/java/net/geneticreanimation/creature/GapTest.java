package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Optional;
import org.jbox2d.common.Vec2;
import org.junit.jupiter.api.Test;

/** Where a gap is when its joint is built: its vectors and arrays copied, so no drive can move it for another. */
class GapTest {
    @Test
    void aGapKeepsItsOwnCopiesOfEveryVectorAndArray() {
        Vec2 middle = new Vec2(1, 2);
        double[] end = {10, 0};
        Gap gap = new Gap(new Vec2(0, 2), middle, new Vec2(2, 2), new Vec2(1, 0), Optional.of(new Gap.Limits(-0.5f, 0.5f)),
                end, new double[] {1, 0});
        middle.set(9, 9);
        end[0] = 99;
        gap.middle().set(7, 7);
        gap.endAInPartPx()[0] = 77;
        gap.axis().set(0, 1);

        assertThat(gap.middle()).isEqualTo(new Vec2(1, 2));
        assertThat(gap.endAInPartPx()).containsExactly(10, 0);
        assertThat(gap.axis()).isEqualTo(new Vec2(1, 0));
        assertThat(gap.axisInPart()).containsExactly(1, 0);
        assertThat(gap.limits()).contains(new Gap.Limits(-0.5f, 0.5f));
    }
}
