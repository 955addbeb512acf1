package net.geneticreanimation.render;

import java.awt.Color;
import java.util.Locale;
import net.geneticreanimation.base.Keyed;

/**
 * The colours around a chart's series: dark, as the window shows them, or light, for print.
 * Immutable.
 */
public enum ChartTheme implements Keyed {
    DARK(Palette.BACKGROUND, Palette.PLOT_BACKGROUND, Palette.GRID, Palette.LABEL),
    /** White paper: dark labels, a pale grid, and each series' colour darkened to stand out on it. */
    LIGHT(Color.WHITE, new Color(250, 250, 252), new Color(205, 207, 215), new Color(35, 37, 45));

    private final Color background;
    private final Color plotBackground;
    private final Color grid;
    private final Color label;

    ChartTheme(Color background, Color plotBackground, Color grid, Color label) {
        this.background = background;
        this.plotBackground = plotBackground;
        this.grid = grid;
        this.label = label;
    }

    public Color background() {
        return background;
    }

    public Color plotBackground() {
        return plotBackground;
    }

    public Color grid() {
        return grid;
    }

    public Color label() {
        return label;
    }

    /** A series' colour in this theme: as it is on dark, darkened on light. */
    public Color series(Color onDark) {
        return this == DARK ? onDark : new Color((int) (onDark.getRed() * 0.62), (int) (onDark.getGreen() * 0.62),
                (int) (onDark.getBlue() * 0.62), onDark.getAlpha());
    }

    /** Its name on the command line: {@code dark} or {@code light}. */
    @Override
    public String key() {
        return name().toLowerCase(Locale.ROOT);
    }
}
