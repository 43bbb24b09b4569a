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
 * <p>The text is the same on every machine (no option's description shows a default that
 * depends on it, such as the cores: {@code --threads} says "all cores"), so what can differ
 * from run to run is only whether picocli colours it (ANSI, when the output is a terminal):
 * one rendering each way. Anything else that picocli reads (its system properties, the
 * colour variables of the environment, Windows) sends the request to picocli itself, and so
 * does a missing resource. {@code HelpTextTest} renders every case with picocli and compares.
 */
public final class HelpText {
    static final String RESOURCE = "help.txt";
    /** Starts each rendering in the resource: {@code plain} or {@code ansi}, then the text to the next one. */
    private static final String SEPARATOR = "\u0000";

    private HelpText() {}

    /** The help as picocli would print it in this process, or null where only picocli can say. */
    static String forThisProcess() {
        Boolean ansi = picocliWouldColour();
        return ansi == null ? null : rendered(ansi);
    }

    /** The rendering kept for this case, or null. */
    static String rendered(boolean ansi) {
        String all;
        try (InputStream in = HelpText.class.getResourceAsStream(RESOURCE)) {
            if (in == null) return null;
            all = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            return null;
        }
        String head = SEPARATOR + (ansi ? "ansi" : "plain") + "\n";
        int start = all.indexOf(head);
        if (start < 0) return null;
        start += head.length();
        int end = all.indexOf(SEPARATOR, start);
        return all.substring(start, end < 0 ? all.length() : end);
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

    /** The build's step: writes the resource into the folder given (target/classes/rt/cli), plain and coloured. */
    public static void main(String[] args) throws IOException {
        StringBuilder out = new StringBuilder();
        for (boolean ansi : new boolean[] {false, true}) {
            out.append(SEPARATOR).append(ansi ? "ansi" : "plain").append('\n').append(picocli(ansi, 1));
        }
        Path dir = Path.of(args[0]);
        Files.createDirectories(dir);
        Files.writeString(dir.resolve(RESOURCE), out, StandardCharsets.UTF_8);
    }
}
