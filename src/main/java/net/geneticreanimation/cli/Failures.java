package net.geneticreanimation.cli;

import java.io.IOException;
import java.io.PrintWriter;
import net.geneticreanimation.io.InputFileException;
import net.geneticreanimation.io.InvalidSettingException;
import net.geneticreanimation.io.OutputFiles;
import picocli.CommandLine;

/**
 * Turns the failures a user can cause into one readable line and an exit code, with no stack
 * trace unless {@code --verbose}: a bad option or setting, a bad input file and an output
 * refused before anything is written ({@link OutputFiles.Refused}: what the path is, where it
 * is, a missing folder, no permission) exit 2; a write that fails once begun (a full disk)
 * exits 1. Anything else is a bug: it is reported as such, exit 1.
 */
final class Failures {
    private Failures() {
    }

    static void install(CommandLine commandLine) {
        commandLine.setParameterExceptionHandler(Failures::usage);
        commandLine.setExecutionExceptionHandler(Failures::execution);
    }

    private static int usage(CommandLine.ParameterException e, String[] args) {
        CommandLine command = e.getCommandLine();
        PrintWriter err = command.getErr();
        err.println(command.getCommandSpec().qualifiedName() + ": " + GroupRules.message(e)
                + " (see '" + command.getCommandSpec().qualifiedName() + " --help')");
        if (isVerbose(command)) {
            e.printStackTrace(err);
        }
        return ExitCode.USAGE;
    }

    private static int execution(Exception e, CommandLine command, CommandLine.ParseResult parseResult) {
        PrintWriter err = command.getErr();
        int code;
        if (e instanceof InputFileException || e instanceof InvalidSettingException) {
            err.println(e.getMessage());
            code = ExitCode.USAGE;
        } else if (e instanceof OutputFiles.Refused) {
            err.println(command.getCommandSpec().qualifiedName() + ": " + e.getMessage());
            code = ExitCode.USAGE;
        } else if (e instanceof IOException) {
            err.println(command.getCommandSpec().qualifiedName() + ": cannot write: " + e.getMessage());
            code = ExitCode.FAILURE;
        } else if (e instanceof InterruptedException) {
            err.println(command.getCommandSpec().qualifiedName() + ": interrupted");
            code = ExitCode.FAILURE;
        } else {
            err.println(command.getCommandSpec().qualifiedName() + ": internal error: " + e
                    + (isVerbose(command) ? "" : " (run with --verbose for details)"));
            code = ExitCode.FAILURE;
        }
        if (isVerbose(command)) {
            e.printStackTrace(err);
        }
        return code;
    }

    private static boolean isVerbose(CommandLine command) {
        Object root = command.getCommandSpec().root().userObject();
        return root instanceof Main main && main.verbose;
    }
}
