package net.geneticreanimation.gui;

import java.util.EnumMap;
import java.util.Map;
import javax.swing.BoxLayout;
import javax.swing.JComponent;
import javax.swing.JPanel;

/**
 * The optional views of one {@link View.Place}, each built from its registry entry and shown
 * while the model shows it, side by side in the registry's order. Confined to the Event
 * Dispatch Thread.
 */
final class PlacedViews extends JPanel {
    private final Map<View, JComponent> built = new EnumMap<>(View.class);

    /** Builds the views placed at {@code place} over {@code model}, beside the {@code world} view. */
    PlacedViews(View.Place place, ViewerModel model, WorldView world) {
        setLayout(new BoxLayout(this, BoxLayout.X_AXIS));
        setOpaque(false);
        for (View view : View.values()) {
            if (view.place() == place) {
                JComponent component = view.build(model, world);
                component.setVisible(model.shows(view));
                built.put(view, component);
                add(component);
            }
        }
        model.addListener(new ModelListener() {
            @Override
            public void viewsChanged() {
                built.forEach((view, component) -> component.setVisible(model.shows(view)));
                revalidate();
                repaint();
            }
        });
    }

    /** The component built for {@code view}, placed here. */
    JComponent get(View view) {
        JComponent component = built.get(view);
        if (component == null) {
            throw new IllegalArgumentException(view + " is not placed here");
        }
        return component;
    }
}
