package net.geneticreanimation.io;

/**
 * Every setting that affects a run's results, by its key in {@code config/default.properties},
 * {@code --config} files and {@code run.properties}; the command-line option of the same name
 * is {@code --key}. The declaration order is the order in which files list them.
 *
 * <p>A setting added after runs were already recorded names the value that those runs used
 * without saying so: a run's {@code run.properties} that lacks the key means that value, so old
 * run folders and recordings keep replaying exactly.
 */
public enum Setting {
    GENERATIONS("generations"),
    POPULATION("population"),
    CROSSOVER_RATE("crossover-rate"),
    MUTATION_RATE("mutation-rate"),
    TOURNAMENT_SIZE("tournament-size"),
    ELITE("elite"),
    SEED("seed"),
    LIFESPAN("lifespan"),
    METRES_PER_PIXEL("metres-per-pixel"),
    TIME_STEP("time-step"),
    VELOCITY_ITERATIONS("velocity-iterations"),
    POSITION_ITERATIONS("position-iterations"),
    GRAVITY("gravity"),
    FRICTION("friction"),
    /** Before it existed every run used the revolute servo. */
    JOINT("joint", "servo"),
    SERVO_GAIN("servo-gain"),
    SERVO_MAX_TORQUE("servo-max-torque"),
    CONTINUOUS_COLLISION("continuous-collision");

    private final String key;
    private final String valueBeforeItExisted;

    Setting(String key) {
        this(key, null);
    }

    Setting(String key, String valueBeforeItExisted) {
        this.key = key;
        this.valueBeforeItExisted = valueBeforeItExisted;
    }

    public String key() {
        return key;
    }

    /**
     * The value that runs recorded before this setting existed used, which a run's settings
     * lacking it therefore mean; null for the settings every run records.
     */
    public String valueBeforeItExisted() {
        return valueBeforeItExisted;
    }

    /** The setting with this key, or null. */
    public static Setting ofKey(String key) {
        for (Setting setting : values()) {
            if (setting.key.equals(key)) {
                return setting;
            }
        }
        return null;
    }
}
