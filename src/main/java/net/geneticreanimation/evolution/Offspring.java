package net.geneticreanimation.evolution;

import java.util.List;

/**
 * The next population before evaluation: the elite, whose scores carry over unchanged (their
 * simulation is deterministic, so running them again would give the same bits), followed by
 * the genomes that still need a fitness. Immutable.
 */
public record Offspring(List<Individual> elite, List<Genome> newcomers) {
    public Offspring {
        elite = List.copyOf(elite);
        newcomers = List.copyOf(newcomers);
    }

    public int size() {
        return elite.size() + newcomers.size();
    }
}
