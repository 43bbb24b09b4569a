package rt.tools;

import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

/**
 * Writes synthetic RTS scenes, an OBJ model to stage, and RTS conversions of OBJ models to
 * standard output: what {@code rt generate} and {@code rt stage} run (rt.cli's doors). The
 * old entry {@code java -cp rt.jar rt.tools.Generate ARGS...} stays as an alias of
 * {@code rt generate ARGS...}, for scripts written before the subcommands. See {@link #USAGE}.
 */
public final class Generate {
    /** The scene kinds, in the order {@link #USAGE} lists them (the command line completes them). */
    public static final java.util.List<String> KINDS = java.util.List.of("checkerboard", "sphere", "spheres", "instances", "nested", "knot", "obj");

    public static final String USAGE = """
            usage: rt generate KIND ARGS... > scene.rts
              checkerboard N          N×N squares, 2N² triangles, and a sphere
              sphere N                tessellated sphere of ~N triangles over a plane
              spheres N [SEED]        N random spheres
              instances K N [SEED]    K×K instances of a ~N-triangle model
              nested D K LEAF [SEED]  models nested D deep, each placing K turned,
                                      scaled copies of the one before; LEAF, in
                                      the innermost: none, sphere or triangle
              knot N                  an OBJ model (not RTS): a trefoil knot tube of
                                      ~N triangles with its normals, to stage
              obj [OPTIONS] FILE.obj  an OBJ model as RTS: v, vn, f (fans; smooth
                                      normals computed where the file has none),
                                      materials from its mtllib files beside it
            obj options:
              --stage                 a complete scene (what rt stage FILE.obj
                                      writes): the model scaled for the seed's
                                      4-decimal numbers, a camera framing it from a
                                      three-quarter view above, key and fill lights,
                                      a reflective ground under it, shadows on;
                                      without --stage, a bare mesh in the model's
                                      units to append to a scene (behind rv 0)
              --up AXIS               the model's up axis: y (default), z, x, -y, -z
                                      or -x
              --keep-units            with --stage: keep the model's units and place
                                      (numbers may then need more decimals than the
                                      seed's format has)
              --aspect W:H            with --stage: the widest picture the camera
                                      frames for (default 16:9; every narrower one
                                      fits too)
              --turn DEG              with --stage: walk the camera this many
                                      degrees round the model (counter-clockwise
                                      seen from above), lights with it
            example:
              rt generate knot 20000 > knot.obj && rt stage knot.obj | rt > knot.png
            """;


    private Generate() {}

    /** The old entry, {@code java -cp rt.jar rt.tools.Generate ARGS...}: {@code rt generate ARGS...}, its messages headed {@code generate:}. */
    public static void main(String[] args) {
        System.exit(run(args, System.out, System.err, "generate"));
    }

    static int run(String[] args, PrintStream stdout, PrintStream err) { return run(args, stdout, err, "generate"); }

    /**
     * {@code rt generate ARGS...}: writes the scene to {@code stdout}, messages to {@code err}
     * headed {@code name:}; returns the exit status (0 written, 1 an OBJ that cannot be staged,
     * 2 bad arguments, with the usage, 3 unreadable, 4 internal error).
     */
    public static int run(String[] args, PrintStream stdout, PrintStream err, String name) {
        for (String a : args) {
            if (a.equals("-h") || a.equals("--help")) {
                stdout.print(USAGE);
                stdout.flush();
                return 0;
            }
        }
        try {
            Writer w = writer(stdout);
            if (args.length < 2) return usage(err, name, args.length == 0 ? null : args[0] + " needs arguments");
            if (args[0].equals("obj")) {
                ObjArgs o = ObjArgs.parse(args);
                return o.file == null ? usage(err, name, "obj needs a FILE.obj") : obj(o, w, err, name);
            }
            if (args[0].equals("knot")) {
                KnotObj.write(w, positive(args[1]));
                w.flush();
                return 0;
            }
            SceneText s = new SceneText(w);
            switch (args[0]) {
                case "checkerboard" -> Generators.checkerboard(s, positive(args[1]));
                case "sphere" -> Generators.sphereScene(s, positive(args[1]));
                case "spheres" -> Generators.sphereField(s, positive(args[1]), seed(args, 2));
                case "instances" -> {
                    if (args.length < 3) return usage(err, name, "instances needs K and N");
                    Generators.instanceGrid(s, positive(args[1]), positive(args[2]), seed(args, 3));
                }
                case "nested" -> {
                    if (args.length < 4) return usage(err, name, "nested needs D, K and LEAF");
                    Generators.nested(s, positive(args[1]), positive(args[2]), leaf(args[3]), seed(args, 4));
                }
                default -> { return usage(err, name, "unknown scene kind '" + args[0] + "'"); }
            }
            s.flush();
            return 0;
        } catch (NumberFormatException e) {
            return usage(err, name, "not a number: " + e.getMessage());
        } catch (IllegalArgumentException e) {
            return usage(err, name, e.getMessage());
        } catch (IOException e) {
            err.println(name + ": " + e.getMessage());
            return 3;
        } catch (RuntimeException e) {
            err.println(name + ": internal error: " + e); // a bug; still no stack trace for the user
            return 4;
        }
    }

    private static Generators.Leaf leaf(String s) {
        return switch (s) {
            case "none" -> Generators.Leaf.NONE;
            case "sphere" -> Generators.Leaf.SPHERE;
            case "triangle" -> Generators.Leaf.TRIANGLE;
            default -> throw new IllegalArgumentException("LEAF is none, sphere or triangle, not '" + s + "'");
        };
    }

    /**
     * {@code rt stage FILE.obj}: {@code obj --stage} with the options as given on the command
     * line (null where not given). A bad option value is thrown as an IllegalArgumentException
     * whose message says what is wrong (the door reports it as a usage error); otherwise returns
     * the exit status as {@link #run} does.
     */
    public static int stage(String file, String up, String aspect, String turn, boolean keepUnits, PrintStream stdout,
            PrintStream err, String name) {
        ObjArgs o = new ObjArgs();
        o.stage = true;
        o.keepUnits = keepUnits;
        o.file = file;
        try {
            if (up != null) o.up = ObjMesh.Axis.parse(up);
            if (aspect != null) o.aspect = aspect(aspect);
            if (turn != null) o.turn = finite(turn, "--turn takes degrees");
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("not a number: " + e.getMessage(), e);
        }
        try {
            return obj(o, writer(stdout), err, name);
        } catch (IOException e) {
            err.println(name + ": " + e.getMessage());
            return 3;
        } catch (RuntimeException e) {
            err.println(name + ": internal error: " + e);
            return 4;
        }
    }

    /** Text to standard output as US-ASCII bytes, straight into the stream (see {@link AsciiWriter}). */
    private static Writer writer(PrintStream stdout) { return new AsciiWriter(stdout); }

    /** What {@code obj [--stage] [--up AXIS] [--keep-units] [--aspect W:H] [--turn DEG] FILE.obj} asks for. */
    private static final class ObjArgs {
        boolean stage, keepUnits;
        ObjMesh.Axis up = ObjMesh.Axis.Y;
        double aspect = Stage.Options.DEFAULT.widestAspect(), turn;
        String file;

        /** Throws IllegalArgumentException (the usage problem) for a bad option; {@code file} null when none was given. */
        static ObjArgs parse(String[] args) {
            ObjArgs o = new ObjArgs();
            for (int i = 1; i < args.length; i++) {
                String a = args[i];
                String value = a.contains("=") && a.startsWith("--") ? a.substring(a.indexOf('=') + 1) : null;
                String option = value != null ? a.substring(0, a.indexOf('=')) : a;
                switch (option) {
                    case "--stage" -> o.stage = true;
                    case "--keep-units" -> o.keepUnits = true;
                    case "--up", "--aspect", "--turn" -> {
                        if (value == null) {
                            if (++i == args.length) throw new IllegalArgumentException(option + " needs a value");
                            value = args[i];
                        }
                        if (option.equals("--up")) o.up = ObjMesh.Axis.parse(value);
                        else if (option.equals("--turn")) o.turn = finite(value, "--turn takes degrees");
                        else o.aspect = aspect(value);
                    }
                    default -> {
                        if (a.startsWith("-") && a.length() > 1) throw new IllegalArgumentException("unknown obj option '" + a + "'");
                        if (o.file != null) throw new IllegalArgumentException("obj takes one FILE.obj, not '" + o.file + "' and '" + a + "'");
                        o.file = a;
                    }
                }
            }
            if (!o.stage && (o.keepUnits || o.aspect != Stage.Options.DEFAULT.widestAspect() || o.turn != 0)) {
                throw new IllegalArgumentException("--keep-units, --aspect and --turn shape a staged scene: add --stage");
            }
            return o;
        }
    }

    /** Converts (or stages) the OBJ model {@code o} asks for. */
    private static int obj(ObjArgs o, Writer w, PrintStream err, String name) throws IOException {
        String file = o.file;
        Warnings warnings = new Warnings(err, name);
        try {
            ObjModel model = ObjModel.load(Path.of(file), o.up, warnings, o.stage ? "the default material"
                    : "the material current where the mesh is appended");
            if (o.stage) {
                Stage.write(model, file, new Stage.Options(o.keepUnits, o.aspect, o.turn), w, warnings);
            } else {
                SceneText s = new SceneText(w);
                ObjToRts.write(model, file, s, warnings);
                s.flush();
            }
            warnings.finish();
            return 0;
        } catch (java.nio.file.InvalidPathException | IOException e) {
            warnings.finish();
            err.println(name + ": cannot read " + file + ": " + reason(e));
            return 3;
        } catch (Stage.Unstageable e) {
            warnings.finish();
            err.println(name + ": " + e.getMessage());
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

    private static int usage(PrintStream err, String name, String problem) {
        if (problem != null) err.println(name + ": " + problem);
        err.print(USAGE);
        return 2;
    }
}
