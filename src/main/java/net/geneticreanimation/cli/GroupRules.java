package net.geneticreanimation.cli;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import picocli.CommandLine;
import picocli.CommandLine.Model.ArgGroupSpec;
import picocli.CommandLine.Model.ArgSpec;
import picocli.CommandLine.Model.OptionSpec;

/**
 * Says a broken option-group rule as the user wrote it: "--check needs --headless or --gif"
 * and "--tasks and --report cannot be combined" instead of picocli's synopsis of the group
 * ("Error: Missing required argument(s): ([--headless] [--gif=OUT.gif])"). The rules are the
 * commands' {@code @ArgGroup}s; only the wording is made here. Stateless.
 */
final class GroupRules {
    private static final Pattern OPTION = Pattern.compile("--[a-z][a-z0-9-]*");
    private static final String MISSING = "Missing required argument(s): ";

    private GroupRules() {
    }

    /** The message of {@code e}, reworded when it is a group's rule; else picocli's, without its "Error: ". */
    static String message(CommandLine.ParameterException e) {
        String text = e.getMessage().startsWith("Error: ") ? e.getMessage().substring("Error: ".length())
                : e.getMessage();
        CommandLine.ParseResult parsed = e.getCommandLine().getParseResult();
        if (parsed == null) {
            return text;
        }
        if (e instanceof CommandLine.MissingParameterException missing && text.startsWith(MISSING)
                && !missing.getMissing().isEmpty() && missing.getMissing().get(0).group() != null) {
            List<String> given = givenIn(missing.getMissing().get(0).group(), parsed);
            String needed = text.substring(MISSING.length());
            List<String> names = names(needed);
            if (!given.isEmpty() && !names.isEmpty()) {
                return String.join(" and ", given) + (given.size() == 1 ? " needs " : " need ")
                        + String.join(needed.contains("[") ? " or " : " and ", names);
            }
        }
        if (e instanceof CommandLine.MutuallyExclusiveArgsException || e instanceof CommandLine.MaxValuesExceededException) {
            for (ArgGroupSpec group : allGroups(e.getCommandLine().getCommandSpec().argGroups())) {
                List<String> combined = firstGivenPerMember(group, parsed);
                if (group.exclusive() && combined.size() > 1) {
                    return String.join(" and ", combined) + " cannot be combined";
                }
            }
        }
        return text;
    }

    /** The options of {@code group} (and of the groups in it) given on the command line, in their order. */
    private static List<String> givenIn(ArgGroupSpec group, CommandLine.ParseResult parsed) {
        List<String> given = new ArrayList<>();
        for (OptionSpec option : parsed.matchedOptions()) {
            if (within(option, group) && !given.contains(option.longestName())) {
                given.add(option.longestName());
            }
        }
        return given;
    }

    /** For each member of an exclusive {@code group} the user gave, the first option given of it. */
    private static List<String> firstGivenPerMember(ArgGroupSpec group, CommandLine.ParseResult parsed) {
        Map<Object, String> first = new LinkedHashMap<>();
        for (OptionSpec option : parsed.matchedOptions()) {
            if (option.group() == group) {
                first.putIfAbsent(option, option.longestName());
            }
            for (ArgGroupSpec member : group.subgroups()) {
                if (within(option, member)) {
                    first.putIfAbsent(member, option.longestName());
                }
            }
        }
        return List.copyOf(first.values());
    }

    private static boolean within(ArgSpec arg, ArgGroupSpec group) {
        for (ArgGroupSpec g = arg.group(); g != null; g = g.parentGroup()) {
            if (g == group) {
                return true;
            }
        }
        return false;
    }

    private static List<ArgGroupSpec> allGroups(List<ArgGroupSpec> groups) {
        List<ArgGroupSpec> all = new ArrayList<>();
        for (ArgGroupSpec group : groups) {
            all.add(group);
            all.addAll(allGroups(group.subgroups()));
        }
        return all;
    }

    private static List<String> names(String synopsis) {
        List<String> names = new ArrayList<>();
        Matcher matcher = OPTION.matcher(synopsis);
        while (matcher.find()) {
            if (!names.contains(matcher.group())) {
                names.add(matcher.group());
            }
        }
        return names;
    }
}
