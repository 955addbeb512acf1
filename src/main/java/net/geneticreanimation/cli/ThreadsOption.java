package net.geneticreanimation.cli;

import net.geneticreanimation.sim.ParallelEvaluator;
import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;

/** {@code --threads}, for the commands that evolve: how many threads evaluate worms. */
public final class ThreadsOption {
    static {
        System.setProperty("available.cores", Integer.toString(Runtime.getRuntime().availableProcessors()));
    }

    @CommandLine.Spec(CommandLine.Spec.Target.MIXEE)
    private CommandSpec mixee;

    @Option(names = "--threads", paramLabel = "N",
            description = "Threads that evaluate worms, 1.." + ParallelEvaluator.MAX_THREADS + " (default: all ${sys:available.cores} cores).")
    Integer threads;

    /** The option's value, or every core if it was not given; the results are the same for any count. */
    int count() {
        int count = threads == null ? Runtime.getRuntime().availableProcessors() : threads;
        if (count < 1 || count > ParallelEvaluator.MAX_THREADS) {
            throw new CommandLine.ParameterException(mixee.commandLine(),
                    "--threads must be in 1.." + ParallelEvaluator.MAX_THREADS + ", was " + count);
        }
        return count;
    }
}
