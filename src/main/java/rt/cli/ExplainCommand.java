package rt.cli;

import java.io.BufferedOutputStream;
import java.io.FileDescriptor;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import rt.explain.ExplanationJson;
import rt.explain.ExplanationText;
import rt.explain.Explainer;
import rt.explain.PixelExplanation;
import rt.parse.ReadResult;
import rt.render.RenderOptions;

/** {@code --explain X,Y}: the command line's door into {@link Explainer} (a class of its own, so a render loads none of it). */
final class ExplainCommand {
    private ExplainCommand() {}

    /**
     * Parses each {@code X,Y} into out[2i], out[2i + 1]; returns what is wrong with the first
     * bad one (naming the image size when it is outside), or null.
     */
    static String parse(List<String> specs, int width, int height, int[] out) {
        for (int i = 0; i < specs.size(); i++) {
            String text = specs.get(i);
            String[] parts = text.split(",", -1);
            int x, y;
            try {
                if (parts.length != 2) throw new NumberFormatException();
                x = Integer.parseInt(parts[0].trim());
                y = Integer.parseInt(parts[1].trim());
            } catch (NumberFormatException e) {
                return "'" + text + "' is not a pixel X,Y (for example --explain 256,128)";
            }
            if (x < 0 || y < 0 || x >= width || y >= height) {
                return "pixel (" + x + ", " + y + ") is outside the " + width + "x" + height + " image (x 0.."
                        + (width - 1) + ", y 0.." + (height - 1) + ")";
            }
            out[2 * i] = x;
            out[2 * i + 1] = y;
        }
        return null;
    }

    /** Writes each pixel's explanation, as text or one JSON document a line, to standard output or {@code output}. */
    static int write(ReadResult read, RenderOptions options, int[] pixels, boolean json, Path output, PrintStream err) {
        Explainer explainer = new Explainer(read.scene(), read.sources(), options);
        try (PrintStream out = new PrintStream(new BufferedOutputStream(output == null
                ? new FileOutputStream(FileDescriptor.out) : Files.newOutputStream(output), 1 << 16), false,
                StandardCharsets.UTF_8)) {
            for (int i = 0; i < pixels.length; i += 2) {
                PixelExplanation e = explainer.explain(pixels[i], pixels[i + 1]);
                if (json) {
                    out.println(ExplanationJson.of(e));
                } else {
                    if (i > 0) out.println();
                    out.print(ExplanationText.of(e));
                }
            }
            out.flush();
            if (out.checkError()) throw new IOException("write failed");
        } catch (IOException e) {
            err.println("rt: cannot write the explanation" + (output == null ? "" : " to " + output) + ": " + e.getMessage());
            return ExitCode.IO;
        }
        return ExitCode.OK;
    }
}
