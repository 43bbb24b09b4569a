package rt.cli;

import java.io.IOException;
import java.io.InputStream;
import java.lang.reflect.Method;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import picocli.CommandLine;

/**
 * {@code rt --help} as picocli renders it, rendered by picocli when rt is built (the build
 * runs {@link #main} after compiling: {@code pom.xml}, exec-maven-plugin) and kept in the
 * resource {@value #RESOURCE}, so that a run asking for help does not start picocli (0.3–0.4 s
 * of reflection and class loading for text that is the same every time).
 *
 * <p>What can differ from run to run is kept apart: the default of {@code --threads} (this
 * machine's cores; its digits can move a line break, so there is one rendering per count
 * of digits, 1–3) and whether picocli colours the text (ANSI, when the output is a terminal:
 * one rendering each way). Anything else that picocli reads (its system properties, the
 * colour variables of the environment, Windows) sends the request to picocli itself, and so
 * does a missing resource. {@code HelpTextTest} renders every case with picocli and compares.
 */
public final class HelpText {
    static final String RESOURCE = "help.txt";
    /** Starts each rendering in the resource: {@code ansi digits}, then the text to the next one. */
    private static final String SEPARATOR = "\u0000";
    static final int MAX_DIGITS = 3;

    private HelpText() {}

    /** The help as picocli would print it in this process, or null where only picocli can say. */
    static String forThisProcess() {
        Boolean ansi = picocliWouldColour();
        return ansi == null ? null : rendered(ansi, Runtime.getRuntime().availableProcessors());
    }

    /** The rendering kept for this case, with {@code threads} put in, or null. */
    static String rendered(boolean ansi, int threads) {
        String digits = Integer.toString(threads);
        if (digits.length() > MAX_DIGITS) return null;
        String all;
        try (InputStream in = HelpText.class.getResourceAsStream(RESOURCE)) {
            if (in == null) return null;
            all = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            return null;
        }
        String head = SEPARATOR + (ansi ? "ansi " : "plain ") + digits.length() + "\n";
        int start = all.indexOf(head);
        if (start < 0) return null;
        start += head.length();
        int end = all.indexOf(SEPARATOR, start);
        String text = all.substring(start, end < 0 ? all.length() : end);
        String placeholder = threadsMarker(placeholderThreads(digits.length()));
        int at = text.indexOf(placeholder);
        if (at < 0) return null;
        return text.substring(0, at) + threadsMarker(threads) + text.substring(at + placeholder.length());
    }

    /**
     * Whether picocli's {@code Ansi.AUTO} would colour the help here, read as picocli 4.7
     * reads it, or null where that depends on more than a terminal on Linux.
     */
    static Boolean picocliWouldColour() {
        if (System.getProperty("picocli.ansi") != null || System.getProperty("picocli.usage.width") != null) return null;
        for (String v : new String[] {"NO_COLOR", "CLICOLOR_FORCE", "CLICOLOR", "ConEmuANSI", "ANSICON"}) {
            if (System.getenv(v) != null) return null;
        }
        if (System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT).startsWith("win")) return null;
        java.io.Console console = System.console();
        if (console == null) return false;
        try { // JDK 22 on: a console even when redirected; picocli asks it whether it is a terminal
            Method isTerminal = java.io.Console.class.getMethod("isTerminal");
            return (Boolean) isTerminal.invoke(console);
        } catch (NoSuchMethodException e) {
            return true;
        } catch (ReflectiveOperationException | RuntimeException e) {
            return null;
        }
    }

    /** picocli's rendering of {@code rt --help} with {@code threads} as the default of --threads. */
    static String picocli(boolean ansi, int threads) {
        CommandLine cl = Main.commandLine(new Main(System.err, threads), System.out, System.err);
        return cl.getUsageMessage(ansi ? CommandLine.Help.Ansi.ON : CommandLine.Help.Ansi.OFF);
    }

    /** The text --threads' default makes in the help. */
    static String threadsMarker(int threads) { return "cores, " + threads + ")"; }

    /** The default rendered for a count of digits: 1, 10, 100. */
    static int placeholderThreads(int digits) {
        int t = 1;
        for (int d = 1; d < digits; d++) t *= 10;
        return t;
    }

    /**
     * The build's step: writes the resource into the folder given (target/classes/rt/cli), one
     * rendering for each case whose --threads default appears exactly once, unbroken.
     */
    public static void main(String[] args) throws IOException {
        StringBuilder out = new StringBuilder();
        for (boolean ansi : new boolean[] {false, true}) {
            for (int digits = 1; digits <= MAX_DIGITS; digits++) {
                String text = picocli(ansi, placeholderThreads(digits));
                String marker = threadsMarker(placeholderThreads(digits));
                if (text.indexOf(marker) < 0 || text.indexOf(marker) != text.lastIndexOf(marker)) continue;
                out.append(SEPARATOR).append(ansi ? "ansi " : "plain ").append(digits).append('\n').append(text);
            }
        }
        Path dir = Path.of(args[0]);
        Files.createDirectories(dir);
        Files.writeString(dir.resolve(RESOURCE), out, StandardCharsets.UTF_8);
    }
}
