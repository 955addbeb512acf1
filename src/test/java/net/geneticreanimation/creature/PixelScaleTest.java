package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

/** The one conversion between the original's pixels (y down) and jbox2d's metres (y up from the ground's top). */
class PixelScaleTest {
    private static final PixelScale SCALE = new PixelScale(0.02);

    @Test
    void lengthsScaleLinearlyAndTheGroundsTopIsHeightZero() {
        assertThat(SCALE.length(50)).isEqualTo(1.0f);
        assertThat(SCALE.x(-25)).isEqualTo(-0.5f);
        assertThat(SCALE.y(PixelScale.GROUND_TOP_PX)).isZero();
        assertThat(SCALE.y(PixelScale.GROUND_TOP_PX - 100)).as("100 px above the ground").isEqualTo(2.0f);
        assertThat(SCALE.y(PixelScale.GROUND_TOP_PX + 10)).as("10 px below it").isCloseTo(-0.2f, within(1e-6f));
    }

    @Test
    void positionsGoBackToTheirPixels() {
        for (double px : new double[] {-300, 0, 17.5, 190, 1234.25}) {
            assertThat(SCALE.xPx(SCALE.x(px))).isCloseTo(px, within(1e-4));
            assertThat(SCALE.yPx(SCALE.y(px))).isCloseTo(px, within(1e-4));
        }
    }

    @Test
    void forcesAndAccelerationsScaleWithLengthAndTorquesWithItsSquare() {
        assertThat(SCALE.acceleration(500)).isCloseTo(10f, within(1e-5f));
        assertThat(SCALE.force(100)).isCloseTo(2f, within(1e-6f));
        assertThat(SCALE.torque(500)).isCloseTo(0.2f, within(1e-6f));
        assertThat(new PixelScale(0.04).torque(500)).isCloseTo(4 * SCALE.torque(500), within(1e-6f));
    }

    @Test
    void theYFlipMirrorsAngles() {
        assertThat(PixelScale.mirrorAngle(0.3)).isEqualTo(-0.3);
        assertThat(PixelScale.mirrorAngle(PixelScale.mirrorAngle(1.25))).isEqualTo(1.25);
    }

    @Test
    void aScaleThatIsNotPositiveAndFiniteIsRefused() {
        assertThatThrownBy(() -> new PixelScale(0)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("metres per pixel must be positive and finite, was 0.0");
        assertThatThrownBy(() -> new PixelScale(Double.POSITIVE_INFINITY)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new PixelScale(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
    }
}
