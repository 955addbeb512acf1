package net.geneticreanimation.io;

/**
 * Every setting that affects a run's results, by its key in {@code config/default.properties},
 * {@code --config} files and {@code run.properties}; the command-line option of the same name
 * is {@code --key}. The declaration order is the order in which files list them.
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
    SERVO_GAIN("servo-gain"),
    SERVO_MAX_TORQUE("servo-max-torque"),
    CONTINUOUS_COLLISION("continuous-collision");

    private final String key;

    Setting(String key) {
        this.key = key;
    }

    public String key() {
        return key;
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
