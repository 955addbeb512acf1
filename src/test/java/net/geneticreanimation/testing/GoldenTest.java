package net.geneticreanimation.testing;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class GoldenTest {
    @Test
    void aDifferenceIsShownAsTheFirstLineThatDiffers() {
        assertThat(Golden.firstDifference("a\nb\nc\n", "a\nB\nc\n"))
                .isEqualTo("at line 2:\n  expected: b\n  actual:   B");
    }

    @Test
    void aMissingEndIsShownAsTheEndOfTheFile() {
        assertThat(Golden.firstDifference("a\nb\n", "a\n"))
                .isEqualTo("at line 2:\n  expected: b\n  actual:   (empty line)");
        assertThat(Golden.firstDifference("a\n", "a"))
                .isEqualTo("at line 2:\n  expected: (empty line)\n  actual:   (end of file)");
    }
}
