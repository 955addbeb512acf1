package net.geneticreanimation.run;

import java.util.List;
import java.util.Optional;
import net.geneticreanimation.evolution.Evaluator;
import net.geneticreanimation.evolution.Evolution;
import net.geneticreanimation.evolution.Generation;
import net.geneticreanimation.evolution.Genome;
import net.geneticreanimation.evolution.Individual;
import net.geneticreanimation.evolution.Score;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.PopulationFile;
import net.geneticreanimation.io.ResumePoint;
import net.geneticreanimation.io.RunConfig;
import net.geneticreanimation.io.RunFolder;
import net.geneticreanimation.sim.Life;
import net.geneticreanimation.sim.ParallelEvaluator;

/**
 * Checks that a saved run's last complete generation holds exactly what an uninterrupted run
 * would have, before the run continues from it: simulating its individuals again, that each
 * scores exactly the fitness the file records; then that they are, in order, those that
 * breeding the generation before gives (generation 0: the run's starting population), since the
 * next generation is bred from them by position. This catches lines swapped or edited by hand
 * and a folder made by a program version that simulates differently, any of which would
 * continue into a run unlike the original. Costs one generation's evaluation; the result does
 * not depend on {@code threads}. Stateless.
 */
final class SavedRunCheck {
    private SavedRunCheck() {
    }

    /** @throws InputFileException naming the line of the first individual that differs */
    static void check(ResumePoint point, int threads) throws InputFileException, InterruptedException {
        if (point.lastComplete().isEmpty()) {
            return;
        }
        RunConfig config = point.config();
        Generation last = point.lastComplete().get();
        List<Genome> genomes = last.individuals().stream().map(Individual::genome).toList();
        try (ParallelEvaluator evaluator = EvolutionRun.evaluator(config, Life.of(config.physics(), config.blueprint(),
                config.lifespan()), threads)) {
            List<Score> scores = evaluator.evaluate(last.number(), genomes, Evaluator.Progress.NONE);
            for (int i = 0; i < genomes.size(); i++) {
                double recorded = last.individuals().get(i).fitness();
                double simulated = scores.get(i).fitness();
                if (Double.compare(recorded, simulated) != 0) {
                    String version = point.version().isEmpty() ? "unknown" : point.version();
                    throw new InputFileException(point.folder().generationFile(last.number()),
                            PopulationFile.FIRST_INDIVIDUAL_LINE + i, "records fitness " + recorded + " but simulating"
                            + " it again gives " + simulated + ": the file was edited, or the run was made by a version"
                            + " that simulates differently (" + version + "); continuing it would not give the run"
                            + " it began");
                }
            }
            // Lines moved together with their fitness pass the simulation; the order is checked by breeding.
            try {
                checkOrder(point, last, new Evolution(EvolutionRun.breeder(config, point.folder()), evaluator,
                        config.seed()));
            } catch (FolderStates.Unreadable e) {
                throw e.problem();
            } catch (net.geneticreanimation.search.Archives.Unreadable e) {
                throw new InputFileException(e.file(), e.line(), e.problem());
            }
        }
    }

    /** Checks that {@code last} holds, in order, the genomes its run made for it. */
    private static void checkOrder(ResumePoint point, Generation last, Evolution evolution)
            throws InputFileException {
        int number = last.number();
        List<Genome> expected;
        String origin;
        if (number == 0) {
            Optional<List<Genome>> start = point.readInitialPopulation();
            expected = start.orElseGet(() -> evolution.randomPopulation(point.config().genomeLength()));
            origin = start.isPresent() ? RunFolder.INITIAL_POPULATION : "the seed's random population";
        } else {
            expected = evolution.genomesAfter(point.readGeneration(number - 1));
            origin = "breeding " + RunFolder.generationFileName(number - 1);
        }
        for (int i = 0; i < expected.size(); i++) {
            Genome held = last.individuals().get(i).genome();
            if (!held.equals(expected.get(i))) {
                int elsewhere = expected.indexOf(held);
                throw new InputFileException(point.folder().generationFile(number),
                        PopulationFile.FIRST_INDIVIDUAL_LINE + i,
                        (elsewhere >= 0 ? "holds the individual that " + origin + " puts on line "
                                + (PopulationFile.FIRST_INDIVIDUAL_LINE + elsewhere) + ": lines were moved"
                                : "is not the individual that " + origin + " gives: the file was edited, or the folder"
                                + " mixes runs") + "; continuing it would not give the run it began");
            }
        }
    }
}
