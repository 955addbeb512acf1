package net.geneticreanimation.creature;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

/** The worm's shape: its segments in a row at the original's spacing, the front one tracked. */
class BodyPlanTest {
    @Test
    void theOriginalWormHasFiveSegmentsFourJointsAndItsFrontTracked() {
        assertThat(BodyPlan.ORIGINAL.segments()).isEqualTo(5);
        assertThat(BodyPlan.ORIGINAL.joints()).isEqualTo(4);
        assertThat(BodyPlan.ORIGINAL.tracked()).isEqualTo(4);
        assertThat(BodyPlan.ORIGINAL.lengthPx()).as("4 spacings and a segment").isEqualTo(140);
    }

    @Test
    void segmentsStartASpacingApartFromTheFirst() {
        assertThat(BodyPlan.startXPx(0)).isEqualTo(BodyPlan.FIRST_X_PX);
        assertThat(BodyPlan.startXPx(3) - BodyPlan.startXPx(2)).isEqualTo(BodyPlan.SPACING_PX);
        // The gap between neighbours is the spacing less a segment: the original's 10 px.
        assertThat(BodyPlan.SPACING_PX - BodyPlan.SEGMENT_WIDTH_PX).isEqualTo(10);
        assertThat(new BodyPlan(BodyPlan.MAX_SEGMENTS).lengthPx())
                .isEqualTo(BodyPlan.startXPx(BodyPlan.MAX_SEGMENTS - 1) - BodyPlan.startXPx(0) + BodyPlan.SEGMENT_WIDTH_PX);
    }

    @Test
    void aWormOfFewerThanTwoOrMoreThanTwelveSegmentsIsRefused() {
        assertThatThrownBy(() -> new BodyPlan(1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessage("segments must be in 2..12, was 1");
        assertThatThrownBy(() -> new BodyPlan(13)).isInstanceOf(IllegalArgumentException.class);
        assertThat(new BodyPlan(2).joints()).isEqualTo(1);
    }
}
