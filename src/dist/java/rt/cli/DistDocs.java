package rt.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import picocli.AutoComplete;
import picocli.CommandLine;
import picocli.codegen.docgen.manpage.ManPageGenerator;

/**
 * Build time (the dist profile): writes, from rt's own command line ({@link Main#commandLine},
 * the definitions {@code --help} prints), the bash completion script (picocli's AutoComplete)
 * and the man page's generated parts. Those come from picocli-codegen's ManPageGenerator, one
 * AsciiDoc page per command, cut here into its sections ({@code NAME-SECTION.adoc}: main-options,
 * stage-synopsis, ...) without their headings, so that src/dist/man/rt.adoc, the page's frame
 * with the hand-written sections (input, messages, environment, files, examples), places each
 * under a heading of its own: one page, rt(1), for rt and its commands.
 * {@code DistDocs MAN_PARTS_DIR COMPLETION_FILE}.
 */
public final class DistDocs {
    static final List<String> SECTIONS = List.of("synopsis", "description", "options", "arguments", "exit-status");

    private DistDocs() {}

    public static void main(String[] args) throws IOException {
        PrintStream nowhere = new PrintStream(java.io.OutputStream.nullOutputStream());
        CommandLine cl = Main.commandLine(nowhere, nowhere);
        Path man = Path.of(args[0]);
        Files.createDirectories(man);
        parts(man, "main", cl.getCommandSpec());
        for (Map.Entry<String, CommandLine> c : cl.getSubcommands().entrySet()) parts(man, c.getKey(), c.getValue().getCommandSpec());
        Path completion = Path.of(args[1]);
        Files.createDirectories(completion.toAbsolutePath().getParent());
        Files.writeString(completion, AutoComplete.bash("rt", cl), StandardCharsets.UTF_8);
    }

    /** The sections of {@code spec}'s generated page, each to {@code NAME-SECTION.adoc}. */
    static void parts(Path dir, String name, CommandLine.Model.CommandSpec spec) throws IOException {
        StringWriter page = new StringWriter();
        try (PrintWriter w = new PrintWriter(page)) {
            ManPageGenerator.writeSingleManPage(w, spec);
        }
        String text = page.toString().replace("\r\n", "\n");
        for (String section : SECTIONS) {
            String begin = "// tag::picocli-generated-man-section-" + section + "[]\n";
            String end = "// end::picocli-generated-man-section-" + section + "[]";
            int a = text.indexOf(begin), b = text.indexOf(end);
            String body = a < 0 || b < a ? "" : text.substring(a + begin.length(), b);
            body = body.replaceFirst("^==[^\n]*\n", ""); // the heading: the frame has its own
            if (section.equals("description")) body = literalBlocks(body);
            Files.writeString(dir.resolve(name + "-" + section + ".adoc"), body.strip() + "\n", StandardCharsets.UTF_8);
        }
    }

    /**
     * Indented lines (a table laid out with spaces, as {@code rt generate --help} lists its
     * kinds) as AsciiDoc literal blocks, so the page keeps their columns instead of running
     * them into a paragraph.
     */
    static String literalBlocks(String body) {
        List<String> out = new ArrayList<>();
        boolean inBlock = false;
        for (String line : body.split("\n", -1)) {
            boolean indented = line.startsWith("  ") && !line.isBlank();
            if (indented && !inBlock) {
                if (!out.isEmpty() && !out.get(out.size() - 1).isEmpty()) out.add("");
                out.add("....");
                inBlock = true;
            } else if (!indented && inBlock) {
                out.add("....");
                out.add("");
                inBlock = false;
            }
            out.add(line);
        }
        if (inBlock) out.add("....");
        return String.join("\n", out);
    }
}
