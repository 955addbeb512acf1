package net.geneticreanimation.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Malformed settings files ({@code --config} files and {@code run.properties}): each is refused
 * with {@code file:line: problem}, whether the file itself is malformed or a value in it is.
 */
class HostileSettingsFileTest {
    @TempDir
    Path temp;

    static Stream<Arguments> malformed() {
        return Stream.of(
                Arguments.of("binary junk", "\u0000\u0001\u00ff\u00fe", 1, "expected key=value, found '????'"),
                Arguments.of("no equals sign", "# settings\npopulation 10\n", 2, "expected key=value, found 'population 10'"),
                Arguments.of("unknown key", "populaton=10\n", 1, "unknown setting 'populaton'"),
                Arguments.of("key set twice", "seed=1\nseed=2\n", 2, "'seed' is set twice"),
                Arguments.of("Infinity", "gravity=Infinity\n", 1, "gravity must be a finite decimal number, was 'Infinity'"),
                Arguments.of("NaN", "friction=NaN\n", 1, "friction must be a finite decimal number, was 'NaN'"),
                Arguments.of("huge number", "population=123456789012345678901234567890\n", 1,
                        "population must be a whole number, was '123456789012345678901234567890'"),
                Arguments.of("negative size", "population=-10\n", 1, "population must be in 2..100000, was -10"),
                Arguments.of("absurd size", "population=1000000000\n", 1, "population must be in 2..100000, was 1000000000"),
                Arguments.of("absurd generations", "generations=999999999999\n", 1,
                        "generations must be in 1..10000000, was 999999999999"),
                Arguments.of("empty value", "lifespan=\n", 1, "lifespan must be a whole number, was ''"),
                Arguments.of("seed beyond 64 bits", "seed=18446744073709551616\n", 1,
                        "seed must be a whole number that fits in 64 bits"),
                Arguments.of("not a boolean", "continuous-collision=yes\n", 1,
                        "continuous-collision must be true or false, was 'yes'"),
                Arguments.of("elite above population", "population=4\nelite=5\n", 2, "elite must be in 0..4, was 5"),
                Arguments.of("time step outside the stable range", "time-step=0.5\n", 1,
                        "time-step must be in [0.001, 0.06666666666666667], was 0.5"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("malformed")
    void aMalformedSettingsFileIsRefusedWithItsLineAndProblem(String name, String text, int line, String problem)
            throws IOException {
        Path file = temp.resolve("settings.properties");
        Files.writeString(file, text, StandardCharsets.ISO_8859_1);
        assertThatThrownBy(() -> RunConfig.from(SettingsFile.defaults().overriddenBy(SettingsFile.read(file))))
                .hasMessageStartingWith(file + ":" + line + ": " + problem)
                .hasMessageNotContaining("\n")
                .satisfies(e -> assertThat(e).isInstanceOfAny(InputFileException.class, InvalidSettingException.class));
    }

    @Test
    void windowsLineEndingsTrailingWhiteSpaceAndAByteOrderMarkLoadAsTheOriginal() throws Exception {
        String text = SettingsFile.format(RunConfig.defaults(), "1.0.0");
        Path plain = temp.resolve("plain.properties");
        Files.writeString(plain, text);
        Path windows = temp.resolve("windows.properties");
        Files.writeString(windows, "\ufeff" + text.replace("\n", " \t\r\n"), StandardCharsets.UTF_8);
        assertThat(RunConfig.from(SettingsFile.read(windows))).isEqualTo(RunConfig.from(SettingsFile.read(plain)));
    }

    @Test
    void tooManyLinesAreRefused() throws IOException {
        Path file = temp.resolve("long.properties");
        Files.writeString(file, "# comment\n".repeat(SettingsFile.MAX_LINES + 1));
        assertThatThrownBy(() -> SettingsFile.read(file))
                .isInstanceOf(InputFileException.class)
                .hasMessage(file + ":" + (SettingsFile.MAX_LINES + 1) + ": too many lines for a settings file");
    }

    @Test
    void aHugeFileIsRefusedWithoutReadingIt() throws IOException {
        Path file = temp.resolve("huge.properties");
        try (RandomAccessFile sparse = new RandomAccessFile(file.toFile(), "rw")) {
            sparse.setLength(1L << 33);
        }
        assertThatThrownBy(() -> SettingsFile.read(file))
                .isInstanceOf(InputFileException.class)
                .hasMessage(file + ": is too large for a settings file (" + (1L << 33) + " bytes; at most 1048576)");
    }
}
