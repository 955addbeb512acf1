package net.geneticreanimation.experiment;

import java.util.ArrayList;
import java.util.List;
import net.geneticreanimation.creature.BodyDefinition;
import net.geneticreanimation.io.SettingValues;
import net.geneticreanimation.io.StatsFile;

/** Small made-up finished runs for the experiment's arithmetic: each generation's best as given. */
final class ResultsFixtures {
    static final Arm BASE = new Arm("base", SettingValues.empty(), List.of());

    private ResultsFixtures() {
    }

    /** A run of seed {@code seed} whose generation g has best {@code bests[g]}, {@code failed} failures in its last. */
    static RunResult run(long seed, String gait, int failed, double... bests) {
        List<StatsFile.Row> rows = new ArrayList<>();
        for (int g = 0; g < bests.length; g++) {
            rows.add(new StatsFile.Row(g, bests[g] - 10, bests[g] - 5, bests[g], g == bests.length - 1 ? failed : 0));
        }
        return new RunResult(new Experiment.Task(BASE, seed), rows, gait, BodyDefinition.WORM);
    }
}
