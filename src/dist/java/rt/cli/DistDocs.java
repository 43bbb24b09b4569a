package rt.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import picocli.AutoComplete;
import picocli.CommandLine;
import picocli.codegen.docgen.manpage.ManPageGenerator;

/**
 * Build time (the dist profile): writes, from rt's own command line ({@link Main#commandLine},
 * the definitions {@code --help} prints), the AsciiDoc man-page sections of rt and of each
 * subcommand (picocli-codegen's ManPageGenerator; src/dist/man/rt.adoc includes them) and the
 * bash completion script (picocli's AutoComplete).
 * {@code DistDocs MAN_ADOC_DIR COMPLETION_FILE}.
 */
public final class DistDocs {
    private DistDocs() {}

    public static void main(String[] args) throws IOException {
        PrintStream nowhere = new PrintStream(java.io.OutputStream.nullOutputStream());
        CommandLine cl = Main.commandLine(nowhere, nowhere);
        Path man = Path.of(args[0]);
        Files.createDirectories(man);
        for (CommandLine c : cl.getSubcommands().values()) write(man.resolve("rt-" + c.getCommandName() + ".adoc"), c.getCommandSpec());
        write(man.resolve("rt-main.adoc"), cl.getCommandSpec());
        Path completion = Path.of(args[1]);
        Files.createDirectories(completion.getParent());
        Files.writeString(completion, AutoComplete.bash("rt", cl), StandardCharsets.UTF_8);
    }

    private static void write(Path file, CommandLine.Model.CommandSpec spec) throws IOException {
        try (PrintWriter w = new PrintWriter(Files.newBufferedWriter(file, StandardCharsets.UTF_8))) {
            ManPageGenerator.writeSingleManPage(w, spec);
        }
    }
}
