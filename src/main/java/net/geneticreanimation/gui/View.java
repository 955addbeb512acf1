package net.geneticreanimation.gui;

/** The window's optional views, which the user may show or hide. Immutable. */
public enum View {
    /** The brain at work beside the world. */
    BRAIN("brain"),
    /** Every worm of the replayed generation at once, not its best alone. */
    WHOLE_GENERATION("generation");

    private final String key;

    View(String key) {
        this.key = key;
    }

    /** The name the command line uses, e.g. {@code gui --show brain,generation}. */
    public String key() {
        return key;
    }
}
