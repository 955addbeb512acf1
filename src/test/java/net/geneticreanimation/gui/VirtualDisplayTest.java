package net.geneticreanimation.gui;

import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.Map;
import org.junit.jupiter.api.Test;
import org.opentest4j.AssertionFailedError;
import org.opentest4j.TestAbortedException;

/** Without a display a window test is skipped on a developer's machine and fails on CI. */
class VirtualDisplayTest {
    @Test
    void withoutADisplayOnCiAWindowTestFails() {
        assertThatThrownBy(() -> VirtualDisplay.unavailable("no Xvfb", Map.of("CI", "true")))
                .isInstanceOf(AssertionFailedError.class).hasMessageContaining("CI=true").hasMessageEndingWith("no Xvfb");
    }

    @Test
    void withoutADisplayElsewhereAWindowTestIsSkipped() {
        assertThatThrownBy(() -> VirtualDisplay.unavailable("no Xvfb", Map.of()))
                .isInstanceOf(TestAbortedException.class).hasMessage("window test skipped: no Xvfb");
        assertThatThrownBy(() -> VirtualDisplay.unavailable("no Xvfb", Map.of("CI", "false")))
                .isInstanceOf(TestAbortedException.class);
    }
}
