package rt.tools;

import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

/**
 * Writes synthetic RTS scenes, and RTS conversions of OBJ models, to standard output (a
 * second entry point of rt.jar, so that {@code java -jar rt.jar < scene.rts} is untouched).
 * See {@link #USAGE}.
 */
public final class Generate {
    static final String USAGE = """
            usage: java -cp rt.jar rt.tools.Generate KIND ARGS... > scene.rts
              checkerboard N            N×N squares, 2N² triangles, and a sphere
              sphere N                  tessellated sphere of ~N triangles over a plane
              spheres N [SEED]          N random spheres
              instances K N [SEED]      K×K instances of a ~N-triangle model
              obj [OPTIONS] FILE.obj    an OBJ model: v, vn, f (fans; smooth normals computed where the
                                        file has none), materials from its mtllib files beside it
            obj options:
              --stage                   a complete scene: the model scaled for the seed's 4-decimal numbers,
                                        a camera framing it from a three-quarter view above, key and fill
                                        lights, a reflective ground under it, shadows on; without --stage,
                                        a bare mesh in the model's units to append to a scene (behind rv 0)
              --up AXIS                 the model's up axis: y (default), z, x, -y, -z or -x
              --keep-units              with --stage: keep the model's units and place (numbers may then
                                        need more decimals than the seed's format has)
              --aspect W:H              with --stage: the widest picture the camera frames for
                                        (default 16:9; every narrower one fits too)
              --turn DEG                with --stage: walk the camera this many degrees round the model
                                        (counter-clockwise seen from above), lights with it
            example:
              java -cp rt.jar rt.tools.Generate obj --stage bunny.obj | java -jar rt.jar > bunny.png
            """;

    private Generate() {}

    public static void main(String[] args) {
        System.exit(run(args, System.out, System.err));
    }

    static int run(String[] args, PrintStream stdout, PrintStream err) {
        for (String a : args) {
            if (a.equals("-h") || a.equals("--help")) {
                stdout.print(USAGE);
                stdout.flush();
                return 0;
            }
        }
        try {
            Writer w = new AsciiWriter(stdout);
            if (args.length < 2) return usage(err, args.length == 0 ? null : args[0] + " needs arguments");
            if (args[0].equals("obj")) return obj(args, w, err);
            SceneText s = new SceneText(w);
            switch (args[0]) {
                case "checkerboard" -> Generators.checkerboard(s, positive(args[1]));
                case "sphere" -> Generators.sphereScene(s, positive(args[1]));
                case "spheres" -> Generators.sphereField(s, positive(args[1]), seed(args, 2));
                case "instances" -> {
                    if (args.length < 3) return usage(err, "instances needs K and N");
                    Generators.instanceGrid(s, positive(args[1]), positive(args[2]), seed(args, 3));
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
        } catch (RuntimeException e) {
            err.println("generate: internal error: " + e); // a bug; still no stack trace for the user
            return 4;
        }
    }

    /** {@code obj [--stage] [--up AXIS] [--keep-units] [--aspect W:H] [--turn DEG] FILE.obj}. */
    private static int obj(String[] args, Writer w, PrintStream err) throws IOException {
        boolean stage = false, keepUnits = false;
        ObjMesh.Axis up = ObjMesh.Axis.Y;
        double aspect = Stage.Options.DEFAULT.widestAspect(), turn = 0;
        String file = null;
        for (int i = 1; i < args.length; i++) {
            String a = args[i];
            String value = a.contains("=") && a.startsWith("--") ? a.substring(a.indexOf('=') + 1) : null;
            String option = value != null ? a.substring(0, a.indexOf('=')) : a;
            switch (option) {
                case "--stage" -> stage = true;
                case "--keep-units" -> keepUnits = true;
                case "--up", "--aspect", "--turn" -> {
                    if (value == null) {
                        if (++i == args.length) return usage(err, option + " needs a value");
                        value = args[i];
                    }
                    if (option.equals("--up")) up = ObjMesh.Axis.parse(value);
                    else if (option.equals("--turn")) turn = finite(value, "--turn takes degrees");
                    else aspect = aspect(value);
                }
                default -> {
                    if (a.startsWith("-") && a.length() > 1) return usage(err, "unknown obj option '" + a + "'");
                    if (file != null) return usage(err, "obj takes one FILE.obj, not '" + file + "' and '" + a + "'");
                    file = a;
                }
            }
        }
        if (file == null) return usage(err, "obj needs a FILE.obj");
        if (!stage && (keepUnits || aspect != Stage.Options.DEFAULT.widestAspect() || turn != 0)) {
            return usage(err, "--keep-units, --aspect and --turn shape a staged scene: add --stage");
        }
        Warnings warnings = new Warnings(err);
        try {
            ObjModel model = ObjModel.load(Path.of(file), up, warnings, stage ? "the default material"
                    : "the material current where the mesh is appended");
            if (stage) {
                Stage.write(model, file, new Stage.Options(keepUnits, aspect, turn), w, warnings);
            } else {
                SceneText s = new SceneText(w);
                ObjToRts.write(model, file, s, warnings);
                s.flush();
            }
            warnings.finish();
            return 0;
        } catch (java.nio.file.InvalidPathException | IOException e) {
            warnings.finish();
            err.println("generate: cannot read " + file + ": " + reason(e));
            return 3;
        } catch (Stage.Unstageable e) {
            warnings.finish();
            err.println("generate: " + e.getMessage());
            return 1;
        }
    }

    /** W:H (or WxH, or one number) as W/H. */
    private static double aspect(String s) {
        String[] wh = s.split("[:xX/]", -1);
        double a = wh.length == 1 ? Double.parseDouble(wh[0]) : wh.length == 2 ? Double.parseDouble(wh[0]) / Double.parseDouble(wh[1]) : Double.NaN;
        if (!(a > 0) || !Double.isFinite(a)) throw new IllegalArgumentException("--aspect takes W:H, e.g. 16:9, not '" + s + "'");
        return a;
    }

    private static double finite(String s, String problem) {
        double v = Double.parseDouble(s);
        if (!Double.isFinite(v)) throw new IllegalArgumentException(problem + ", not '" + s + "'");
        return v;
    }

    private static String reason(Exception e) {
        if (e instanceof java.nio.file.InvalidPathException) return "not a valid path";
        if (e instanceof java.nio.file.NoSuchFileException) return "no such file";
        if (e instanceof java.nio.file.AccessDeniedException) return "permission denied";
        return e.getMessage() != null ? e.getMessage() : e.getClass().getSimpleName();
    }

    private static int positive(String s) {
        int n = Integer.parseInt(s);
        if (n < 1) throw new IllegalArgumentException("counts must be at least 1: " + s);
        return n;
    }

    private static long seed(String[] args, int at) { return args.length > at ? Long.parseLong(args[at]) : 1; }

    private static int usage(PrintStream err, String problem) {
        if (problem != null) err.println("generate: " + problem);
        err.print(USAGE);
        return 2;
    }
}
