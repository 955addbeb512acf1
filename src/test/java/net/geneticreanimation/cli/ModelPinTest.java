package net.geneticreanimation.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.ArrayList;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import net.geneticreanimation.creature.JointKind;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.SettingsFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Pins what the model computes: a change of these bytes is a change of the model, which must
 * be a deliberate, versioned one (old run folders and {@code recordings/} keep replaying
 * exactly). run.properties is not pinned by its bytes, since new settings may add keys to it;
 * instead an old run.properties without them must still load and replay exactly.
 */
class ModelPinTest {
    /**
     * SHA-256 of the files of {@code evolve --seed 7 --generations 3 --joint servo --model 1}: the
     * model as it was before the joint setting.
     */
    private static final Map<String, String> SERVO_SEED_7 = new LinkedHashMap<>();
    /**
     * SHA-256 of the files of {@code evolve --seed 7 --generations 3 --model 1}: model 1's
     * default, with the original's joint, as it was before model 2.
     */
    private static final Map<String, String> ORIGINAL_SEED_7 = new LinkedHashMap<>();
    /** SHA-256 of the files of {@code evolve --seed 7 --generations 3}: the built-in defaults, model 2. */
    private static final Map<String, String> MODEL_2_SEED_7 = new LinkedHashMap<>();

    static {
        SERVO_SEED_7.put("generation-0.txt", "a1186385650fa8e66713e1400d392d6dc9e3217d1433a1f9c747b70430932508");
        SERVO_SEED_7.put("generation-1.txt", "59231db757733b6bdce75dcdfa17d3ccc8522f308288e401edc7f9c727a3b4ec");
        SERVO_SEED_7.put("generation-2.txt", "06641316b741b17ef41430141b4f460ea6929494dc041b2fd276e79f3c41ee3c");
        SERVO_SEED_7.put("best-0.txt", "cf8c02befe297ae7bc28e936c9be45a4a8263960d15cd1d303e6cae117d10502");
        SERVO_SEED_7.put("best-1.txt", "cf8c02befe297ae7bc28e936c9be45a4a8263960d15cd1d303e6cae117d10502");
        SERVO_SEED_7.put("best-2.txt", "cf8c02befe297ae7bc28e936c9be45a4a8263960d15cd1d303e6cae117d10502");
        SERVO_SEED_7.put("stats.csv", "b3c01ba1abd5f7e88d3a2875629006b6ba0ab92c791c6f2d50f7f3848023037e");
        ORIGINAL_SEED_7.put("generation-0.txt", "64cf8e0750a55bae1555ac98b4c7bd9883fe98fabf084082c2d9c8be1ca2e350");
        ORIGINAL_SEED_7.put("generation-1.txt", "71dcf52d3c7c6cb1c2f5dd823471b4feb21977e6c8c4f87124e230727b27ded1");
        ORIGINAL_SEED_7.put("generation-2.txt", "9e055c8601c2359bf5d20d8d7324d5c125b0deb3bdf1813c2ce0845f01b2694a");
        ORIGINAL_SEED_7.put("best-0.txt", "40c67560caaff813f7a234edc8095d722872f8147a5271bcc0ef4b9960441644");
        ORIGINAL_SEED_7.put("best-1.txt", "40c67560caaff813f7a234edc8095d722872f8147a5271bcc0ef4b9960441644");
        ORIGINAL_SEED_7.put("best-2.txt", "40c67560caaff813f7a234edc8095d722872f8147a5271bcc0ef4b9960441644");
        ORIGINAL_SEED_7.put("stats.csv", "23aad8b7ae2ad38b82dc2c7561ce4487ed1ceb81f3f894ea237efbf1fe4f6b1d");
        MODEL_2_SEED_7.put("generation-0.txt", "1d1565b07a75e8dcf9b11a794f8a0e0816aa636cc5ccf1af1f7d4dda5143740d");
        MODEL_2_SEED_7.put("generation-1.txt", "11ae37c34047839a7edffba8ac37335fbb72d148949a730256fb62be23e2edfb");
        MODEL_2_SEED_7.put("generation-2.txt", "bcdc68be45985f8ce79d711819398ab4a97b43e9bb357795e3b968fea6594c14");
        MODEL_2_SEED_7.put("best-0.txt", "d32e274674f70fddf4d8cebb6335c1f54007d0a45d6464d91de78645091ad31b");
        MODEL_2_SEED_7.put("best-1.txt", "d32e274674f70fddf4d8cebb6335c1f54007d0a45d6464d91de78645091ad31b");
        MODEL_2_SEED_7.put("best-2.txt", "d32e274674f70fddf4d8cebb6335c1f54007d0a45d6464d91de78645091ad31b");
        MODEL_2_SEED_7.put("stats.csv", "d4b857d943922f82b10f7f593ffd6d9095a6898bdaa99da10b5b35576b6e8722");
    }

    private static final String FIXTURES = "/net/geneticreanimation/model/";

    static String sha256(Path file) throws IOException {
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(Files.readAllBytes(file)));
        } catch (NoSuchAlgorithmException e) {
            throw new AssertionError(e);
        }
    }

    private static Map<String, String> hashes(Path folder, Iterable<String> names) throws IOException {
        Map<String, String> hashes = new LinkedHashMap<>();
        for (String name : names) {
            hashes.put(name, sha256(folder.resolve(name)));
        }
        return hashes;
    }

    private static void copyFixture(String name, Path to) throws IOException {
        try (InputStream in = ModelPinTest.class.getResourceAsStream(FIXTURES + name)) {
            assertThat(in).as(name).isNotNull();
            Files.copy(in, to);
        }
    }

    @Test
    void theServoJointGivesThePinnedBytes(@TempDir Path dir) throws IOException {
        Path run = dir.resolve("run");

        Cli result = Cli.run("evolve", "--seed", "7", "--generations", "3", "--joint", "servo", "--model", "1",
                "--out", run.toString());

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(hashes(run, SERVO_SEED_7.keySet())).containsExactlyEntriesOf(SERVO_SEED_7);
    }

    @Test
    void modelOnesDefaultGivesItsPinnedBytes(@TempDir Path dir) throws IOException {
        Path run = dir.resolve("run");

        Cli result = Cli.run("evolve", "--seed", "7", "--generations", "3", "--model", "1", "--out", run.toString());

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(Files.readString(run.resolve("run.properties"))).contains("\nmodel=1\n").contains("\njoint=original\n");
        assertThat(hashes(run, ORIGINAL_SEED_7.keySet())).containsExactlyEntriesOf(ORIGINAL_SEED_7);
    }

    @Test
    void theBuiltInDefaultsGiveModelTwosPinnedBytes(@TempDir Path dir) throws IOException {
        Path run = dir.resolve("run");

        Cli result = Cli.run("evolve", "--seed", "7", "--generations", "3", "--out", run.toString());

        assertThat(result.exitCode()).as(result.err()).isZero();
        assertThat(Files.readString(run.resolve("run.properties"))).contains("\nmodel=2\n").contains("\njoint=original\n");
        assertThat(hashes(run, MODEL_2_SEED_7.keySet())).containsExactlyEntriesOf(MODEL_2_SEED_7);
    }

    @Test
    void aModelOneRunCutShortResumesAsModelOne(@TempDir Path dir) throws IOException {
        Path run = dir.resolve("run");
        Cli made = Cli.run("evolve", "--seed", "7", "--generations", "3", "--model", "1", "--out", run.toString());
        assertThat(made.exitCode()).as(made.err()).isZero();
        Files.delete(run.resolve("generation-2.txt"));
        Files.delete(run.resolve("best-2.txt"));
        List<String> stats = Files.readAllLines(run.resolve("stats.csv"));
        Files.write(run.resolve("stats.csv"), stats.subList(0, stats.size() - 1));

        Cli resumed = Cli.run("evolve", "--resume", run.toString());

        assertThat(resumed.exitCode()).as(resumed.err()).isZero();
        assertThat(hashes(run, ORIGINAL_SEED_7.keySet())).containsExactlyEntriesOf(ORIGINAL_SEED_7);
    }

    @Test
    void anOldRunPropertiesStillLoadsAndReplaysExactly(@TempDir Path dir) throws IOException {
        copyFixture("servo-seed7-run.properties", dir.resolve("run.properties"));
        copyFixture("servo-seed7-best-2.txt", dir.resolve("best-2.txt"));
        assertThat(sha256(dir.resolve("best-2.txt"))).isEqualTo(SERVO_SEED_7.get("best-2.txt"));

        Cli result = Cli.run("replay", dir.resolve("best-2.txt").toString(), "--headless", "--check");

        assertThat(result.exitCode()).as(result.out() + result.err()).isZero();
        assertThat(result.out()).contains("exact match");
    }

    @Test
    void anOldRunPropertiesWithoutAJointMeansTheServoItRanWith(@TempDir Path dir) throws Exception {
        Path settings = dir.resolve("run.properties");
        copyFixture("servo-seed7-run.properties", settings);
        assertThat(Files.readString(settings)).doesNotContain("joint");

        RunConfig config = RunConfig.from(SettingsFile.readRun(settings));

        assertThat(config.physics().joint()).isEqualTo(JointKind.SERVO);
    }

    @Test
    void everyShippedRecordingReplaysExactly() throws IOException {
        List<Path> recordings = new ArrayList<>();
        try (DirectoryStream<Path> folders = Files.newDirectoryStream(Path.of("recordings"), Files::isDirectory)) {
            folders.forEach(folder -> recordings.add(folder.resolve("best.txt")));
        }
        assertThat(recordings).isNotEmpty();
        for (Path best : recordings) {
            Cli result = Cli.run("replay", best.toString(), "--headless", "--check");

            assertThat(result.exitCode()).as(best + ": " + result.out() + result.err()).isZero();
            assertThat(result.out()).as(best.toString()).contains("exact match");
        }
    }
}
