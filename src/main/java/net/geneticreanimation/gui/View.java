package net.geneticreanimation.gui;

import java.awt.event.KeyEvent;
import java.util.Arrays;
import java.util.Iterator;
import java.util.List;
import javax.swing.JComponent;
import net.geneticreanimation.base.Keyed;

/**
 * The window's optional views, which the user may show or hide: the one registry of them. The
 * View menu's check boxes (name, key, tooltip), {@code gui --show} (its names, in its help
 * and its errors) and where a view sits in the window ({@link Place}, built by {@link
 * PlacedViews}) are made from these entries, so a new view is one entry here plus what it
 * draws. Immutable.
 */
public enum View implements Keyed {
    /** The brain at work beside the world. */
    BRAIN("brain", "Brain", KeyEvent.VK_B, "The replayed animal's brain at work beside the world", Place.BESIDE_WORLD,
            (model, world) -> new BrainView(model, world::setHighlightedJoint)),
    /** Every animal of the replayed generation at once, not its best alone. */
    WHOLE_GENERATION("generation", "Whole generation", KeyEvent.VK_W,
            "Every animal of the replayed generation at once, the best on top and labelled"),
    /** The replayed generation at a glance: its fitness histogram, a thumbnail and a table row per individual. */
    POPULATION("population", "Population", KeyEvent.VK_P,
            "The replayed generation at a glance: its fitness histogram and every individual, fittest first, as a"
            + " thumbnail and a table row; click one to replay it", Place.BESIDE_CHART,
            (model, world) -> new PopulationView(model)),
    /** Debug drawing over the world, as the jbox2d testbed's: contacts, centres of mass, joints, the path. */
    DEBUG("debug", "Debug drawing", KeyEvent.VK_D,
            "Over the world: contact points, each part's centre of mass, joint anchors and limits, and the tracked"
            + " part's path"),
    /** The behaviours a run found: a map-elites run's map, its elites' fitness over two descriptors; a novelty run's archive. */
    MAP("map", "Map of behaviours", KeyEvent.VK_M,
            "A map-elites run's map: each cell's elite, coloured by its fitness, over two of its descriptors; click a"
            + " cell to replay its elite. A novelty run's archive: its behaviours as points", Place.BESIDE_CHART,
            (model, world) -> MapView.inWindow(model));

    private final String key;
    private final String label;
    private final int keyCode;
    private final String tooltip;
    private final Place place;
    private final Builder builder;

    /** Where a view sits in the window. */
    enum Place {
        /** Drawn in the world view itself: no component of its own. */
        IN_THE_WORLD,
        /** Right of the world view. */
        BESIDE_WORLD,
        /** Right of the fitness chart. */
        BESIDE_CHART
    }

    /** Builds a view's component over the model, beside the world view. */
    interface Builder {
        JComponent build(ViewerModel model, WorldView world);
    }

    /** A view drawn in the world view. */
    View(String key, String label, int keyCode, String tooltip) {
        this(key, label, keyCode, tooltip, Place.IN_THE_WORLD, null);
    }

    View(String key, String label, int keyCode, String tooltip, Place place, Builder builder) {
        this.key = key;
        this.label = label;
        this.keyCode = keyCode;
        this.tooltip = tooltip;
        this.place = place;
        this.builder = builder;
        if ((place == Place.IN_THE_WORLD) != (builder == null)) {
            throw new IllegalArgumentException(key + ": a view with a place of its own is built, one in the world is not");
        }
    }

    /** Where it sits in the window. */
    Place place() {
        return place;
    }

    /** Its component, for a view with a place of its own. */
    JComponent build(ViewerModel model, WorldView world) {
        return builder.build(model, world);
    }

    /** The name the command line uses, e.g. {@code gui --show brain,generation}. */
    @Override
    public String key() {
        return key;
    }

    /** Its name in the View menu. */
    String label() {
        return label;
    }

    /** The key that shows or hides it (a {@link KeyEvent} code, without modifiers). */
    int keyCode() {
        return keyCode;
    }

    /** Its tooltip in the View menu, naming its key. */
    String tooltip() {
        return tooltip + " (" + KeyEvent.getKeyText(keyCode) + ")";
    }

    /** The command-line names of the views, e.g. "brain, generation". */
    public static String keys() {
        return Keyed.keys(List.of(values()));
    }

    /** The command-line names, for picocli's help ({@code ${COMPLETION-CANDIDATES}}). */
    public static final class Keys implements Iterable<String> {
        @Override
        public Iterator<String> iterator() {
            return Arrays.stream(values()).map(View::key).iterator();
        }
    }
}
