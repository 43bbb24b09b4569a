package rt.tools;

import java.io.BufferedReader;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStreamWriter;
import java.io.PrintStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Writes synthetic RTS scenes to standard output (a second entry point of rt.jar, so that
 * {@code java -jar rt.jar < scene.rts} is untouched):
 *
 * <pre>
 * java -cp rt.jar rt.tools.Generate checkerboard N          N×N squares, 2N² triangles
 * java -cp rt.jar rt.tools.Generate sphere N                tessellated sphere of ~N triangles
 * java -cp rt.jar rt.tools.Generate spheres N [SEED]        N random spheres
 * java -cp rt.jar rt.tools.Generate instances K N [SEED]    K×K instances of a ~N-triangle model
 * java -cp rt.jar rt.tools.Generate obj FILE.obj            OBJ mesh → RTS (positions, normals, faces)
 * </pre>
 */
public final class Generate {
    private Generate() {}

    public static void main(String[] args) {
        System.exit(run(args, System.out, System.err));
    }

    static int run(String[] args, PrintStream stdout, PrintStream err) {
        try {
            Writer w = new BufferedWriter(new OutputStreamWriter(stdout, StandardCharsets.US_ASCII), 1 << 16);
            SceneText s = new SceneText(w);
            if (args.length < 2) return usage(err, null);
            switch (args[0]) {
                case "checkerboard" -> Generators.checkerboard(s, positive(args[1]));
                case "sphere" -> Generators.sphereScene(s, positive(args[1]));
                case "spheres" -> Generators.sphereField(s, positive(args[1]), seed(args, 2));
                case "instances" -> {
                    if (args.length < 3) return usage(err, "instances needs K and N");
                    Generators.instanceGrid(s, positive(args[1]), positive(args[2]), seed(args, 3));
                }
                case "obj" -> {
                    ObjToRts obj = new ObjToRts();
                    try (BufferedReader in = Files.newBufferedReader(Path.of(args[1]), StandardCharsets.UTF_8)) {
                        obj.read(in);
                    }
                    if (obj.skippedFaces() > 0) err.println("generate: " + obj.skippedFaces() + " face(s) with a missing vertex left out");
                    obj.write(s);
                }
                default -> { return usage(err, "unknown scene kind '" + args[0] + "'"); }
            }
            s.flush();
            return 0;
        } catch (NumberFormatException e) {
            return usage(err, "not a number: " + e.getMessage());
        } catch (IllegalArgumentException e) {
            return usage(err, e.getMessage());
        } catch (IOException e) {
            err.println("generate: " + e.getMessage());
            return 3;
        }
    }

    private static int positive(String s) {
        int n = Integer.parseInt(s);
        if (n < 1) throw new IllegalArgumentException("counts must be at least 1: " + s);
        return n;
    }

    private static long seed(String[] args, int at) { return args.length > at ? Long.parseLong(args[at]) : 1; }

    private static int usage(PrintStream err, String problem) {
        if (problem != null) err.println("generate: " + problem);
        err.println("usage: java -cp rt.jar rt.tools.Generate checkerboard N | sphere N | spheres N [SEED]"
                + " | instances K N [SEED] | obj FILE.obj");
        return 2;
    }
}
