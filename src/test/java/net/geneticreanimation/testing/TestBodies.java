package net.geneticreanimation.testing;

import java.net.URISyntaxException;
import java.net.URL;
import java.nio.file.Path;
import java.util.List;

/**
 * The body files of src/test/resources/bodies: the plans the shipped animals follow (a
 * quadruped, a biped, a radial animal) and the largest body allowed, for tests and the
 * stability sweep whatever the program ships.
 */
public final class TestBodies {
    public static final List<String> NAMES = List.of("test-quadruped", "test-biped", "test-starfish", "test-chain-16");
    /**
     * A body file's text of three parts: a torso, a head joined by muscles, a tail turned
     * 0.5 rad joined by a servo; the head tracked. Saved as three.body, its body is "three".
     */
    public static final String THREE_PARTS = String.join("\n",
            "part torso 60 12 -250 150",
            "part head 20 10 -205 150",
            "part tail 30 8 -296 162 angle 0.5",
            "joint neck torso head -217.5 150 drive muscle",
            "joint hip torso tail -282 154 drive servo",
            "track head", "");

    private TestBodies() {
    }

    /** The file of test body {@code name}. */
    public static Path path(String name) {
        URL url = TestBodies.class.getResource("/bodies/" + name + ".body");
        if (url == null) {
            throw new IllegalArgumentException("no test body " + name);
        }
        try {
            return Path.of(url.toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    /** Whether the program holds the shipped body {@code name} (the bodies are written one by one). */
    public static boolean shipped(String name) {
        return TestBodies.class.getResource("/net/geneticreanimation/bodies/" + name + ".body") != null;
    }
}
