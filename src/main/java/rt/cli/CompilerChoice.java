package rt.cli;

import java.io.File;
import java.io.FileOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import rt.render.RenderOptions;
import rt.scene.Scene;

/**
 * Which of the JVM's two compilers makes rt's per-ray code: C1 alone when the render is
 * small, C1 then C2 (the JVM's default) when it is long.
 *
 * <p>Why: on two cores, a render of a few million rays is over before C2 has paid for
 * itself. C2 compiles {@code Tracer.shade} and the intersector's loops for a second or more
 * of one core's time, and that core is one of the two the render threads need. Its code is
 * about 1.5 times as fast per ray as C1's, so it wins only on long renders. Measured on
 * 3s-with-checks (6 lights, shadows, 4 bounces; CPU seconds, whole process, 3 interleaved
 * runs at load 6–8): at 512² C1 alone 1.0 against 1.5–1.9; at 2048² 14–20 against 9.4; the
 * staged bunny at 1024² 3.1–4.2 against 4.1–5.4; the nine course scenes in one batch
 * 2.6–3.4 against 3.3–4.7; but at 1024² 3s-with-checks (7·10⁶ rays by the estimate below)
 * already 3.8–4.2 against 3.1–3.5. {@link #C1_RAY_LIMIT} sits below that crossover.
 *
 * <p>How: a jar cannot give its JVM flags, but the JVM's {@code Compiler.directives_add}
 * diagnostic command (what {@code jcmd PID Compiler.directives_add FILE} sends) can tell it,
 * at run time, not to give rt's per-ray methods ({@link #RAY_CODE}) to C2; they are then compiled by C1 with full
 * optimisation, the helpers of {@link #C1_INLINE} inlined into them. {@link DiagnosticCommand} says how the command is reached. Where that fails
 * (another JDK, a JDK from 23 on without {@code --add-opens}, a JVM that refuses the
 * directive) nothing changes but speed. Neither compiler changes a result: Java's floating
 * point is the same in the interpreter, C1 and C2.
 */
final class CompilerChoice {
    /** Renders estimated at up to this many rays keep rt's per-ray code to C1. */
    static final double C1_RAY_LIMIT = 4e6;

    /** For a batch, before any scene is read: the lights per scene assumed. */
    private static final int TYPICAL_SHADOW_LIGHTS = 3;

    private static boolean decided;
    /**
     * Set by {@link Main#main}: only a JVM started as rt is steered. A host that calls
     * {@link Main#run} (the tests, a program embedding rt) keeps its own compilation policy.
     */
    private static volatile boolean ownProcess;

    private CompilerChoice() {}

    /**
     * Rays a render will trace, roughly: a primary ray per sample, and a shadow ray per light
     * at each when shadows are on (mirror rays, which depend on what the rays hit, left out).
     * An adaptive render counts {@link #ADAPTIVE_SAMPLES} samples a pixel, not its budget: it
     * casts one everywhere and refines only where the picture needs it (3s at 512² with
     * {@code --adaptive --spp 16}: 6.5·10⁶ rays cast of a budget of 29·10⁶, and C1 alone
     * took 1.8 s of CPU against C2's 2.7 s).
     */
    static double estimatedRays(RenderOptions options, int shadowLights) {
        double samples = options.adaptive() ? Math.min(options.samples(), ADAPTIVE_SAMPLES) : options.samples();
        return (double) options.width() * options.height() * samples * (1 + shadowLights);
    }

    /** Samples a pixel counted for an adaptive render (its first pass and a typical refinement). */
    static final int ADAPTIVE_SAMPLES = 2;

    static int shadowLights(Scene scene) {
        return scene.settings().shadows() ? scene.lights().size() : 0;
    }

    /** Lets this JVM's compilers be steered: it was started to run rt ({@link Main#main}). */
    static void steerThisProcess() { ownProcess = true; }

    /** For one scene about to be rendered, which places {@code planes} planes in the world. */
    static void forRender(RenderOptions options, Scene scene, int planes) {
        choose(estimatedWork(estimatedRays(options, shadowLights(scene)), planes));
    }

    /**
     * Rays weighed by what each costs where the scene has many planes, which no box bounds:
     * every ray tests every plane, at about an eighth of a course scene's whole ray each in
     * C1's code. So past some 60 planes a 512² render is a long one: C2's plane loop is three
     * times as fast (512², one light, 3 interleaved whole-process runs each, C1 against C2:
     * 49 planes 0.25–0.35 s against 0.25–0.26 s; 100: 0.31–0.35 against 0.25–0.30; 256:
     * 0.63–0.75 against 0.35–0.43; 1000: 2.4–3.1 against 0.9–1.3; 4000: 10.0–11.4 against
     * 3.3–4.5).
     */
    static double estimatedWork(double rays, int planes) { return rays * (1 + planes / PLANES_PER_RAY); }

    /** Plane tests that cost what a course scene's ray does, in C1's code. */
    static final double PLANES_PER_RAY = 8;

    /** For a batch: the options are all that is known; every scene shares the choice. */
    static void forBatch(RenderOptions options) {
        choose(estimatedRays(options, TYPICAL_SHADOW_LIGHTS));
    }

    /**
     * Set ({@code -Drt.training=true}) in the run bin/rt makes its class-data archive with
     * (CDS, or JDK 25's AOT cache). The archive keeps each method as the run left it, its
     * "not to be compiled by C2" mark included: a directive given there would keep the per-ray
     * code from C2 in every later run, long renders too (3s-with-checks at 1024², JDK 17: 35 %
     * more CPU). So it goes through the same steps, its classes archived, with a pattern that
     * matches no method.
     */
    static final boolean TRAINING = Boolean.getBoolean("rt.training");

    /** The first choice holds for the process: code C1 has compiled finally stays C1's. */
    static synchronized void choose(double rays) {
        if (decided || !ownProcess) return;
        decided = true;
        if (TRAINING) keepToC1("\"rt/cli/CompilerChoice$NoSuchClass.noSuchMethod\"");
        else if (rays <= C1_RAY_LIMIT) keepToC1(RAY_CODE);
    }

    /**
     * The code that runs per ray: the shading and sampling loops and the intersector. The BVH
     * build is left to the default: its work grows with the triangles, not the rays (a
     * 10⁶-triangle mesh at 512²: build 1.26–1.36 s with C2 against 1.69 s with C1 alone).
     */
    static final String RAY_CODE = "\"rt/render/*.*\", \"rt/accel/Intersector*.*\"";

    /**
     * The helpers of a nested search's step into a level (and Math.max, which the ball test
     * and the shading use), for C1 to inline where the per-ray code calls them. C1 inlines
     * nothing over 35 bytes of bytecode on its own, and a call spills every value live in a
     * register around it; a level entered is a dozen such calls. Inlined (the directive's c1
     * {@code inline}, which lifts that size limit for these alone), a 24-deep cloud's render
     * (`rt generate nested 24 10 sphere`, 512², whole process, 3 interleaved runs) took
     * 2.13–2.21 s against 2.44–2.47 s, its triangle twin 2.53–2.79 s against 2.89–3.19 s.
     * More (the box, sphere and triangle tests into the tree walks, the heap's sift) gave
     * nothing more.
     */
    static final String C1_INLINE = "\"+java/lang/Math.max\", \"+rt/accel/Intersector.key\", "
            + "\"+rt/accel/Intersector.entryOf\", \"+rt/accel/Intersector.put\", "
            + "\"+rt/accel/Intersector.pushStack\", \"+rt/accel/Intersector.pushQueue\", "
            + "\"+rt/accel/Intersector.popQueue\", \"+rt/accel/Intersector.begin\", "
            + "\"+rt/accel/Intersector.beginMapped\", \"+rt/accel/Intersector.intoChild\", "
            + "\"+rt/accel/Intersector.loadNode\", \"+rt/accel/Intersector.newNode\", "
            + "\"+rt/accel/Intersector.childEntries\", \"+rt/accel/Intersector.sortByEntry\"";

    /** Tells the JVM to compile methods matching {@code patterns} (directive syntax, comma-separated) with C1 only; false where it cannot. */
    static boolean keepToC1(String patterns) {
        File directive = null;
        try {
            directive = writeDirective("[{ match: [" + patterns + "], c2: { Exclude: true }, c1: { inline: [" + C1_INLINE + "] } }]");
            String answer = DiagnosticCommand.execute("Compiler.directives_add " + directive);
            return answer != null && answer.contains("1 compiler directives added");
        } catch (IOException e) {
            return false;
        } finally {
            if (directive != null) directive.delete(); // the JVM has parsed it; one left behind would be harmless
        }
    }

    /**
     * Writes {@code text} to a new file in the temporary folder, named by the clock and created
     * exclusively ({@code File.createNewFile}: it fails rather than open a file or link that is
     * there), a name another process has taken tried again with a new one. Not
     * {@code Files.createTempFile}: its random name initialises {@code SecureRandom} and the
     * security providers, 25–30 ms of a run; nor the process id, which {@code ProcessHandle}
     * gets by starting a thread pool; nor {@code Files.newOutputStream}: twenty channel classes.
     */
    static File writeDirective(String text) throws IOException {
        File dir = new File(System.getProperty("java.io.tmpdir"));
        for (int attempt = 0; ; attempt++) {
            File file = new File(dir, "rt-c1-" + Long.toHexString(System.nanoTime()) + ".json");
            if (file.createNewFile()) {
                try (FileOutputStream out = new FileOutputStream(file)) {
                    out.write(text.getBytes(StandardCharsets.US_ASCII));
                }
                return file;
            }
            if (attempt == 9) throw new IOException("no new file name in " + dir);
        }
    }
}
