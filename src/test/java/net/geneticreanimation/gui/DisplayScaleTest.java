package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** The window's scale from the desktop's Xft.dpi. */
class DisplayScaleTest {
    @Test
    void aScreenOf192DpiScalesTheWindowTwice() {
        assertThat(DisplayScale.scaleFor("RESOURCE_MANAGER(STRING) = \"Xft.antialias:\\t1\\nXft.dpi:\\t192\\n\""))
                .contains("2");
        assertThat(DisplayScale.scaleFor("Xft.antialias:\t1\nXft.dpi:\t288\n")).contains("3");
    }

    @Test
    void anOrdinaryOrHalfwayScreenKeepsScaleOne() {
        assertThat(DisplayScale.scaleFor("Xft.dpi:\t96\n")).isEmpty();
        assertThat(DisplayScale.scaleFor("Xft.dpi:\t144\n")).isEmpty();
        assertThat(DisplayScale.scaleFor("RESOURCE_MANAGER:  not found.\n")).isEmpty();
    }
}
