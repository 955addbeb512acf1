package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;

/** A view's place is its registry entry's: built, placed and shown with the model, without a display. */
class PlacedViewsTest {
    @Test
    void eachPlaceHoldsTheViewsItsEntriesName() {
        ViewerModel model = new HandSteppedModel().model;
        WorldView world = new WorldView(List::of);
        PlacedViews besideWorld = new PlacedViews(View.Place.BESIDE_WORLD, model, world);
        PlacedViews besideChart = new PlacedViews(View.Place.BESIDE_CHART, model, world);

        assertThat(besideWorld.get(View.BRAIN)).isInstanceOf(BrainView.class);
        assertThat(besideChart.get(View.POPULATION)).isInstanceOf(PopulationView.class);
        assertThat(besideWorld.getComponentCount() + besideChart.getComponentCount()).isEqualTo(
                (int) java.util.Arrays.stream(View.values()).filter(v -> v.place() != View.Place.IN_THE_WORLD).count());
        assertThatThrownBy(() -> besideWorld.get(View.POPULATION)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> besideWorld.get(View.DEBUG)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void aPlacedViewIsShownWhileTheModelShowsIt() {
        ViewerModel model = new HandSteppedModel().model;
        PlacedViews beside = new PlacedViews(View.Place.BESIDE_WORLD, model, new WorldView(List::of));
        assertThat(beside.get(View.BRAIN).isVisible()).isFalse();

        model.setShown(View.BRAIN, true);
        assertThat(beside.get(View.BRAIN).isVisible()).isTrue();
        model.setShown(View.BRAIN, false);
        assertThat(beside.get(View.BRAIN).isVisible()).isFalse();
    }
}
