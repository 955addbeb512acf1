package net.geneticreanimation.cli;

import net.geneticreanimation.sim.ParallelEvaluator;
import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;

/**
 * {@code --threads}, for the commands that evaluate animals: how many threads do. Every core by
 * default; a command's default value provider may say otherwise (soak: one).
 */
public final class ThreadsOption {
    static {
        System.setProperty("available.cores", Integer.toString(Runtime.getRuntime().availableProcessors()));
    }

    @CommandLine.Spec(CommandLine.Spec.Target.MIXEE)
    private CommandSpec mixee;

    @Option(names = "--threads", paramLabel = "N", defaultValue = "${sys:available.cores}",
            description = "Threads that evaluate individuals, 1.." + ParallelEvaluator.MAX_THREADS
                    + " (default: ${DEFAULT-VALUE}; this machine has ${sys:available.cores} cores).")
    int threads;

    /** The option's value, checked; the results are the same for any count. */
    int count() {
        int count = threads;
        if (count < 1 || count > ParallelEvaluator.MAX_THREADS) {
            throw new CommandLine.ParameterException(mixee.commandLine(),
                    "--threads must be in 1.." + ParallelEvaluator.MAX_THREADS + ", was " + count);
        }
        return count;
    }
}
