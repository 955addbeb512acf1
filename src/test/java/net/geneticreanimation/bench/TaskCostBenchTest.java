package net.geneticreanimation.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import net.geneticreanimation.creature.Blueprint;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.TerrainFile;
import net.geneticreanimation.sim.PhysicsSettings;
import net.geneticreanimation.sim.Task;
import org.junit.jupiter.api.Test;

/** Every task's tally timed against the evaluation it belongs to, in one measurement. */
class TaskCostBenchTest {
    @Test
    void everyTaskGetsARowWithItsTallysShareOfAnEvaluation() {
        PhysicsSettings flat = RunConfig.defaults().physics();
        List<TaskCostBench.Setup> setups = Task.ALL.stream().map(task -> new TaskCostBench.Setup(task,
                task == Task.CLIMB ? flat.toBuilder().task(task).terrain(TerrainFile.shipped("steps-up")).build()
                        : flat.withTask(task))).toList();
        List<Genome> genomes = EvaluationBench.sampleGenomes(2, 1, Blueprint.ORIGINAL);
        List<TaskCostBench.Row> rows = TaskCostBench.measure(setups, Blueprint.ORIGINAL, 200, genomes, 0, 1);

        assertThat(rows).extracting(TaskCostBench.Row::task).containsExactlyElementsOf(Task.ALL);
        for (TaskCostBench.Row row : rows) {
            assertThat(row.evaluationNanosPerStep().median()).as(row.task().key()).isPositive();
            assertThat(row.tallyNanosPerStep().median()).isNotNegative();
            // Its size is measured by bench --tasks with warm-ups (docs/performance.md): a cold test only checks it is one.
            assertThat(row.share()).as(row.task().key()).isNotNegative().isLessThan(Double.POSITIVE_INFINITY);
        }
        assertThat(TaskCostBench.keyValues(rows)).containsKeys("task.jump.tally_over_evaluation",
                "task.follow.evaluation_ns_per_step", "task.climb.tally_ns_per_step");
        assertThat(TaskCostBench.table(rows)).hasSize(Task.ALL.size() + 1);
    }

    @Test
    void aRecordedLifePlayedBackGivesTheTallyTheFitnessTheLifeScored() {
        PhysicsSettings jump = RunConfig.defaults().physics().withTask(Task.JUMP);
        Genome genome = EvaluationBench.sampleGenomes(1, 3, Blueprint.ORIGINAL).get(0);
        TaskCostBench.Recorded life = TaskCostBench.Recorded.of(genome, jump, Blueprint.ORIGINAL, 300);
        assertThat(life.steps()).isEqualTo(300);
        double scored = net.geneticreanimation.sim.Trial.evaluate(genome, jump, Blueprint.ORIGINAL, 300).fitness();
        assertThat(life.fitness(Task.JUMP, jump)).isEqualTo(scored);
    }
}
