package rt.cli;

import java.awt.AWTError;
import java.awt.GraphicsEnvironment;
import java.awt.HeadlessException;
import java.io.BufferedOutputStream;
import java.io.FileDescriptor;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import rt.output.PngWriter;
import rt.parse.Diagnostic;
import rt.parse.ReadResult;
import rt.parse.SceneReader;
import rt.parse.SourceInput;
import rt.parse.SourceMap;
import rt.render.Image;
import rt.render.Mode;
import rt.render.RayStats;
import rt.render.RenderOptions;
import rt.render.Renderer;
import rt.watch.Snapshot;
import rt.window.ViewWindow;

/** {@code java -jar rt.jar [options] [FILE...] < scene.rts > out.png} */
@Command(name = "rt", mixinStandardHelpOptions = true, versionProvider = Main.Version.class, sortOptions = false,
        description = {
            "Renders an RTS scene, read from standard input (or from the FILEs, concatenated in order), "
                    + "and writes a PNG image to standard output or to the --output file (or, with --window, "
                    + "shows it in a window you can move the view in). With --output-dir, each FILE is a scene "
                    + "of its own, rendered to DIR/NAME.png in one run.", ""},
        exitCodeListHeading = "%nExit status:%n",
        exitCodeList = {"0:image written (input messages, if any, were printed), or the window closed",
            "1:--strict, and the input had warnings or errors: no image", "2:bad command line",
            "3:input unreadable, output unwritable, or standard output is a terminal; or --window found no display",
            "4:internal error"},
        footer = {"", "Messages about the input go to standard error as FILE:LINE: warning|error: text",
            "(rts:LINE when the scene comes from standard input)",
            "", "Examples:", "  rt < scene.rts > out.png",
            "  rt --output-dir renders scenes/course/*.rts",
            "  rt compare expected-images/course renders",
            "  rt generate knot 20000 > knot.obj && rt stage knot.obj | rt > knot.png",
            "  (rt COMMAND --help documents each command; a scene file named like a",
            "  command is given as ./NAME)"})
public final class Main implements Callable<Integer> {
    @Parameters(arity = "0..*", paramLabel = "FILE", description = "scene files, read in order as one input (default: standard input)")
    private List<Path> files = new ArrayList<>();

    @Option(names = {"-o", "--output"}, paramLabel = "FILE", description = "write the PNG here instead of standard output")
    private Path output;

    @Option(names = "--output-dir", paramLabel = "DIR", description = "batch: render each FILE as a scene of its own into DIR/NAME.png"
            + " (NAME: the file name without .rts; DIR is made if missing), the other options applying to all;"
            + " the exit status is the worst over the scenes, in the order 4, 3, 1, 0")
    private Path outputDir;

    @Option(names = "--size", paramLabel = "WxH", converter = SizeConverter.class, description = "image size (default: 512x512)")
    Size size = new Size(512, 512);

    @Option(names = "--threads", paramLabel = "N", description = "render threads (default: all cores); the image is the same for any N")
    private int threads = Runtime.getRuntime().availableProcessors();

    @Option(names = "--spp", paramLabel = "N", description = "samples per pixel, stratified over the pixel (default: 1, the reference;"
            + " with --adaptive the most per pixel, default 64)")
    private Integer samples; // null: not given

    /** With --adaptive and no --spp, refinement may go up to this many samples per pixel. */
    static final int DEFAULT_ADAPTIVE_SAMPLES = 64;

    @Option(names = "--adaptive", description = "adaptive anti-aliasing: 1 sample per pixel, more only where the image needs them, --spp at most")
    private boolean adaptive;

    @Option(names = "--threshold", paramLabel = "T", description = "with --adaptive: refine while a pixel's contrast or error exceeds T of 255 levels (default: 2)")
    private Double threshold; // null: not given

    @Option(names = "--precise", description = "precise mode: renormalised curved-triangle normals, scale-aware shadow rays, "
            + "shadow rays of curved triangles from the smooth surface (no shadow terminator)")
    private boolean precise;

    @Option(names = "--strict", description = "any warning or error in the input: exit 1 without writing an image")
    private boolean strict;

    @Option(names = "--window", description = "show the scene in a window instead of writing a PNG: arrow keys turn, W/S/A/D move, R resets, Ctrl+S saves the view, a click explains a pixel; it follows the FILEs, rendering each save (docs/window.md)")
    private boolean window;

    @Option(names = "--stats", description = "print scene, acceleration and ray statistics to standard error")
    private boolean stats;

    @Option(names = "--explain", paramLabel = "X,Y", description = "instead of an image, write the ray tree behind pixel"
            + " (X, Y) (0,0 top left) with the scene lines it came from, as rendered with the other options; repeatable")
    private List<String> explain = new ArrayList<>();

    @Option(names = "--explain-format", paramLabel = "FORMAT", completionCandidates = ExplainFormats.class,
            description = "text (default) or json (one document a line)")
    private String explainFormat; // null: not given
    /** With --explain: the pixels, x and y in turn. */
    private int[] explainPixels;

    private final PrintStream err;
    /** With --window: the input as read, which the window follows when it is files. */
    private Snapshot windowInput;

    Main(PrintStream err) { this.err = err; }

    /** With {@code threads} as the default of --threads (and so in --help) instead of this machine's cores. */
    Main(PrintStream err, int threads) {
        this(err);
        this.threads = threads;
    }

    public static void main(String[] args) {
        CompilerChoice.steerThisProcess();
        System.exit(run(args, System.out, System.err));
    }

    /** Runs the command line as {@code main} would, messages to {@code err}; returns the exit status. */
    public static int run(String[] args, PrintStream err) { return run(args, System.out, err); }

    /**
     * Runs the command line as {@code main} would, messages to {@code err} and the text that
     * {@code compare} prints to {@code out} (a render's PNG goes to the standard output itself);
     * returns the exit status.
     */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        if (FastPath.helpOrVersion(args, out)) return ExitCode.OK;
        Main direct = FastPath.parse(args, err);
        if (direct != null) return direct.callReportingErrors();
        try {
            return commandLine(new Main(err), out, err).execute(args);
        } catch (Error e) { // picocli hands on Errors; no stack trace reaches the user
            return crashed(e, err);
        }
    }

    /** The subcommands' names: a scene file of such a name is given as {@code ./NAME}. */
    static final java.util.Set<String> SUBCOMMANDS = java.util.Set.of("compare", "generate", "stage");

    /**
     * rt's command line as picocli runs it: {@code main} with its subcommands and handlers.
     * It is the one definition of every option: {@link HelpText} renders --help from it, and
     * the build writes the man page and the shell completion from it.
     */
    static CommandLine commandLine(Main main, PrintStream out, PrintStream err) {
        CommandLine cl = new CommandLine(main);
        cl.addSubcommand("compare", new CompareCommand(out, err));
        CommandLine generate = new CommandLine(new GenerateCommand(out, err));
        generate.setUnmatchedOptionsArePositionalParams(true); // obj's options are Generate's to parse
        generate.getCommandSpec().usageMessage().description(concat(generate.getCommandSpec().usageMessage().description(),
                GenerateCommand.kindHelp()));
        cl.addSubcommand("generate", generate);
        cl.addSubcommand("stage", new StageCommand(out, err));
        cl.setOut(new java.io.PrintWriter(out, true));
        cl.setErr(new java.io.PrintWriter(err, true));
        cl.setExecutionExceptionHandler((e, cmd, parsed) -> crashed(e, err));
        cl.setExecutionStrategy(parsed -> {
            // 'rt --size 8x8 compare a b': picocli would run compare and drop the render options unsaid
            if (parsed.hasSubcommand() && (!parsed.matchedOptions().isEmpty() || !parsed.matchedPositionals().isEmpty())) {
                err.println("rt: '" + parsed.subcommand().commandSpec().name() + "' must come first: rt "
                        + parsed.subcommand().commandSpec().name() + " [options] ...");
                return ExitCode.USAGE;
            }
            return new CommandLine.RunLast().execute(parsed);
        });
        cl.setParameterExceptionHandler((e, a) -> {
            String name = e.getCommandLine().getCommandSpec().qualifiedName();
            err.println(name + ": " + e.getMessage());
            err.println("Try '" + name + " --help' for the options.");
            return ExitCode.USAGE;
        });
        return cl;
    }

    /** {@link #commandLine(Main, PrintStream, PrintStream)} for a fresh {@code Main}: the build's man page and completion. */
    static CommandLine commandLine(PrintStream out, PrintStream err) { return commandLine(new Main(err), out, err); }

    private static String[] concat(String[] a, String[] b) {
        String[] all = java.util.Arrays.copyOf(a, a.length + b.length);
        System.arraycopy(b, 0, all, a.length, b.length);
        return all;
    }

    /** The values of --explain-format, for the completion. */
    static final class ExplainFormats implements Iterable<String> {
        @Override
        public java.util.Iterator<String> iterator() { return List.of("text", "json").iterator(); }
    }

    /** The one-line report of a failure inside rt (a bug, or memory too small for the scene). */
    private static int crashed(Throwable e, PrintStream err) { return crashed(e, err, "rt: "); }

    /** As {@link #crashed(Throwable, PrintStream)}, the message starting with {@code prefix} ({@code rt: FILE: } in a batch). */
    static int crashed(Throwable e, PrintStream err, String prefix) {
        if (e instanceof OutOfMemoryError) {
            err.println(prefix + "out of memory: the scene needs more than the " + (Runtime.getRuntime().maxMemory() >> 20)
                    + " MB Java was given (run java -Xmx...)");
        } else {
            err.println(prefix + "internal error: " + e + " (please report it, with the scene)");
            if (System.getenv("RT_DEBUG") != null) e.printStackTrace(err);
        }
        return ExitCode.INTERNAL;
    }

    @Override
    public Integer call() throws IOException {
        if (threads < 1) return usage("--threads must be at least 1");
        if (window || !explain.isEmpty()) Renderer.enableProbes(); // before anything renders: a plain render keeps them compiled out
        int spp = samples != null ? samples : adaptive ? DEFAULT_ADAPTIVE_SAMPLES : 1;
        if (spp < 1) return usage("--spp must be at least 1");
        if (threshold != null && (!(threshold >= 0) || Double.isInfinite(threshold))) {
            return usage("--threshold must be a number at least 0");
        }
        if (threshold != null && !adaptive) err.println("rt: warning: --threshold has no effect without --adaptive");
        if (adaptive) {
            long used = 1; // the adaptive sampler's levels have 4^L samples
            while (used * 4 <= spp) used *= 4;
            if (used != spp) err.println("rt: warning: --adaptive refines in powers of 4: at most " + used + " samples per pixel, not " + spp);
        }
        if (window && output != null) return usage("--window shows the image in a window; it cannot be used with -o");
        if (outputDir != null) {
            if (output != null) return usage("--output-dir writes DIR/NAME.png for each FILE; it cannot be used with -o");
            if (window) return usage("--output-dir writes images; it cannot be used with --window");
            if (files.isEmpty()) return usage("--output-dir needs the scene FILEs to render (one image each)");
        }
        if (!explain.isEmpty()) {
            if (window) return usage("--explain writes an explanation, not a window; it cannot be used with --window");
            if (outputDir != null) return usage("--explain writes an explanation, not images; it cannot be used with --output-dir");
            if (explainFormat != null && !explainFormat.equals("text") && !explainFormat.equals("json")) {
                return usage("--explain-format must be text or json, not '" + explainFormat + "'");
            }
            explainPixels = new int[2 * explain.size()];
            String problem = ExplainCommand.parse(explain, size.width(), size.height(), explainPixels);
            if (problem != null) return usage("--explain " + problem);
            if (stats) err.println("rt: warning: --stats has no effect with --explain");
        } else if (explainFormat != null) {
            err.println("rt: warning: --explain-format has no effect without --explain");
        }
        if (explainPixels == null && !window && output == null && outputDir == null && Terminal.isTerminal(1)) {
            err.println("rt: standard output is a terminal; not writing PNG bytes there.");
            err.println("Redirect it, as in: rt < scene.rts > out.png   (or use -o out.png)");
            return ExitCode.IO;
        }
        RenderOptions options = new RenderOptions(size.width(), size.height(), spp, precise ? Mode.PRECISE : Mode.REFERENCE, threads,
                adaptive, threshold == null ? RenderOptions.DEFAULT_THRESHOLD : threshold);
        if (outputDir != null) return Batch.run(this, options);
        return render(files, output, options, "rt: ");
    }

    /**
     * Reads {@code scene} (standard input when empty), then renders it to {@code target}
     * (standard output when null) or shows it in the window; returns the exit status. The
     * messages that are not about a line of the input begin with {@code prefix}.
     */
    int render(List<Path> scene, Path target, RenderOptions options, String prefix) throws IOException {
        long start = System.nanoTime();
        ReadResult read;
        long inputBytes;
        // a long load shows its progress on a terminal, as a long render does (not while the user types the scene there)
        boolean typed = scene.isEmpty() && Terminal.isTerminal(0);
        LoadProgress load = window || explainPixels != null || typed || !Terminal.isTerminal(2) ? null
                : new LoadProgress(err, size(scene));
        try (SourceInput in = input(scene)) {
            read = SceneReader.read(in, load);
            inputBytes = in.bytesRead();
        } catch (NoSuchFileException e) {
            if (load != null) load.finish();
            err.println("rt: cannot read " + e.getFile() + ": no such file");
            return ExitCode.IO;
        } catch (IOException e) {
            if (load != null) load.finish();
            err.println(prefix + "cannot read the input: " + e.getMessage());
            return ExitCode.IO;
        }
        long readNanos = System.nanoTime() - start;
        if (load != null) load.finish();
        for (Diagnostic d : read.diagnostics()) err.println(d.format(read.sources()));
        if (strict && !read.diagnostics().isEmpty()) {
            err.println(prefix + "--strict: " + read.diagnostics().size() + " problem(s) in the input; no image written");
            return ExitCode.INPUT_REJECTED;
        }

        if (window) {
            ViewWindow w = openWindow(read, options);
            read = null; // the window keeps what it renders from: let the scene model and the input's bytes go
            windowInput = null;
            return w == null ? ExitCode.IO : awaitClosed(w);
        }
        if (explainPixels != null) {
            return ExplainCommand.write(read, options, explainPixels, "json".equals(explainFormat), target, err);
        }
        if (load != null) load.building(read.scene());
        long setUpStart = System.nanoTime();
        Renderer renderer = new Renderer(read.scene(), options);
        long choiceStart = System.nanoTime();
        if (!renderer.nothingToHit()) { // no rays, no compiler to choose
            CompilerChoice.forRender(options, read.scene(), renderer.geometry().planeCount());
        }
        setUpStart += System.nanoTime() - choiceStart; // the set-up reported is the renderer's alone
        rt.scene.Camera camera = read.scene().camera();
        int lines = read.lines();
        read = null; // the renderer keeps what it needs: let the scene model go before the BVH build
        renderer.prepare();
        if (load != null) load.finish();
        long renderStart = System.nanoTime();
        Image image;
        if (Terminal.isTerminal(2)) {
            int tiles = Renderer.tileCount(options.width(), options.height());
            ProgressBar bar = new ProgressBar(err, tiles);
            image = renderer.render(camera, options.width(), options.height(), options.samples(), () -> false, bar);
            bar.finish();
        } else {
            image = renderer.render(camera);
        }
        long renderNanos = System.nanoTime() - renderStart;

        try (OutputStream out = target == null
                ? new BufferedOutputStream(new FileOutputStream(FileDescriptor.out), 1 << 16)
                : new BufferedOutputStream(create(target), 1 << 16)) {
            PngWriter.write(image, out);
        } catch (IOException e) {
            err.println(prefix + "cannot write the image" + (target == null ? "" : " to " + target) + ": " + e.getMessage());
            return ExitCode.IO;
        }
        long abandoned = renderer.lastStats().abandoned();
        if (abandoned > 0) {
            err.println(prefix + "warning: " + abandoned + " rays stopped after " + rt.accel.Intersector.LEVEL_BUDGET
                    + " nested model instances each and kept the nearest surface found by then: the scene's models"
                    + " place copies that a ray cannot tell apart (overlapping, or closer together than rounding)");
        }
        if (stats) {
            RayStats r = renderer.lastStats();
            err.printf("%s%d lines read in %.1f ms (%.1f MB, %.1f MB/s)%n", prefix, lines, readNanos / 1e6, inputBytes / 1e6,
                    inputBytes / 1e6 / (readNanos / 1e9));
            long buildNanos = renderer.bvhBuildNanos();
            double sah = renderer.bvhSahCost(); // NaN: no mesh has a tree, and so no build rate either
            String build = Double.isNaN(sah) ? ""
                    : String.format("%.2f M triangles/s, SAH cost %.2f; ", renderer.storedTriangleCount() / (buildNanos / 1e3), sah);
            err.printf("%s%s primitives (%d triangles stored, %s mesh instances), %d BVH nodes built in %.1f ms"
                    + " (%sscene set-up %.1f ms)%n", prefix, count(renderer.primitiveCount()), renderer.storedTriangleCount(),
                    count(renderer.meshInstanceCount()), renderer.bvhNodeCount(), buildNanos / 1e6, build,
                    (renderStart - setUpStart) / 1e6);
            if (renderer.levelCount() > 0) {
                err.printf("%s%d models kept as levels of their own, nesting %d deep, placed %s times%n", prefix,
                        renderer.levelCount(), renderer.levelHeight(), count(renderer.levelInstanceCount()));
            }
            err.printf("%srays: %d primary, %d shadow, %d reflection%n", prefix, r.primary(), r.shadow(), r.reflection());
            err.printf("%srender %.1f ms with %d threads, %.2f M rays/s%n", prefix, renderNanos / 1e6, threads,
                    r.total() / (renderNanos / 1e3));
        }
        return ExitCode.OK;
    }

    /** A count for --stats; one held at Long.MAX_VALUE (10 copies nested 24 deep are 10²⁴) says so. */
    private static String count(long n) { return n == Long.MAX_VALUE ? "over 9.2e18" : String.valueOf(n); }

    /**
     * {@code Files.newOutputStream(target)}, as a {@link FileOutputStream} where it can be (no
     * channel classes to load); where that fails, {@code Files} tries, and so throws the
     * exception, and message, it always did.
     */
    static OutputStream create(Path target) throws IOException {
        if (target.getFileSystem() == java.nio.file.FileSystems.getDefault()) {
            try {
                return new FileOutputStream(target.toFile());
            } catch (java.io.FileNotFoundException e) {
                // Files says why
            }
        }
        return Files.newOutputStream(target);
    }

    /** The window on the input just read, or null (said why) when there is no display. */
    private ViewWindow openWindow(ReadResult read, RenderOptions options) {
        if (GraphicsEnvironment.isHeadless()) return noDisplay("no display (is DISPLAY set?)");
        try {
            return ViewWindow.show(windowInput, read, options, strict, Path.of("").toAbsolutePath(), System.out, err);
        } catch (HeadlessException | AWTError e) {
            return noDisplay(e.getMessage());
        }
    }

    private ViewWindow noDisplay(String why) {
        err.println("rt: --window cannot open a window: " + why);
        return null;
    }

    private static int awaitClosed(ViewWindow w) {
        try {
            w.awaitClosed();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        return ExitCode.OK;
    }

    /** {@link #call()} with the execution exception handler's behaviour, for the fast path. */
    private int callReportingErrors() {
        try {
            return call();
        } catch (Exception | Error e) {
            return crashed(e, err);
        }
    }

    /** {@link #render} for one scene of a batch: a failure inside rt is reported for that scene, and the batch goes on. */
    int renderReportingErrors(List<Path> scene, Path target, RenderOptions options, String prefix) {
        try {
            return render(scene, target, options, prefix);
        } catch (Exception | Error e) {
            return crashed(e, err, prefix);
        }
    }

    PrintStream err() { return err; }

    Path outputDir() { return outputDir; }

    List<Path> files() { return files; }

    /**
     * The common command lines (no arguments, or only well-formed options and files) parsed
     * by hand: picocli's reflection and class loading cost about 0.1 s of a 0.3 s run.
     * Anything else (help, version, a bad or unknown option) returns null and goes to picocli,
     * which owns every message.
     */
    static final class FastPath {
        private FastPath() {}

        /**
         * {@code --help} or {@code --version} alone: written as picocli writes them, without
         * picocli's start (170 classes, reflection; 0.3-0.4 s): the help as picocli rendered it
         * when rt was built ({@link HelpText}), the version from {@link Version}. False where
         * that cannot be sure to be picocli's text, and then picocli writes it.
         */
        static boolean helpOrVersion(String[] args, PrintStream out) {
            if (args.length != 1) return false;
            String text = switch (args[0]) {
                case "-h", "--help" -> HelpText.forThisProcess();
                case "-V", "--version" -> Version.plainText();
                default -> null;
            };
            if (text == null) return false;
            out.print(text);
            out.flush();
            return true;
        }

        static Main parse(String[] args, PrintStream err) {
            Main m = new Main(err);
            try {
                for (int i = 0; i < args.length; i++) {
                    String a = args[i];
                    String value = null;
                    int eq = a.indexOf('=');
                    if (a.startsWith("--") && eq > 0) {
                        value = a.substring(eq + 1);
                        a = a.substring(0, eq);
                    }
                    switch (a) {
                        case "--precise" -> { if (value != null) return null; m.precise = true; }
                        case "--strict" -> { if (value != null) return null; m.strict = true; }
                        case "--stats" -> { if (value != null) return null; m.stats = true; }
                        case "--adaptive" -> { if (value != null) return null; m.adaptive = true; }
                        case "-o", "--output", "--output-dir", "--size", "--threads", "--spp", "--threshold" -> {
                            if (value == null) {
                                if (i + 1 >= args.length) return null;
                                value = args[++i];
                            }
                            if (value.isEmpty() || value.startsWith("-")) return null;
                            switch (a) {
                                case "--size" -> {
                                    m.size = Size.parse(value);
                                    if (m.size == null) return null; // picocli says why
                                }
                                case "--threads" -> m.threads = Integer.parseInt(value);
                                case "--spp" -> m.samples = Integer.parseInt(value);
                                case "--threshold" -> m.threshold = Double.parseDouble(value);
                                case "--output-dir" -> m.outputDir = Path.of(value);
                                default -> m.output = Path.of(value);
                            }
                        }
                        default -> {
                            if (a.startsWith("-") || value != null || SUBCOMMANDS.contains(a)) return null; // a subcommand
                            m.files.add(Path.of(a));
                        }
                    }
                }
            } catch (RuntimeException e) { // a malformed value: picocli reports it
                return null;
            }
            return m;
        }
    }

    private int usage(String message) {
        err.println("rt: " + message);
        return ExitCode.USAGE;
    }

    /**
     * Standard input, or the scene's files as one input whose lines messages name by file.
     * With --window it is first read whole into {@link #windowInput}, whose files the window follows.
     */
    private SourceInput input(List<Path> scene) throws IOException {
        if (scene.isEmpty() && Terminal.isTerminal(0)) err.println("rt: reading the scene from the terminal; end it with Ctrl-D");
        if (window) {
            windowInput = scene.isEmpty() ? Snapshot.of(SourceMap.STANDARD_INPUT_NAME, System.in.readAllBytes()) : Snapshot.read(scene);
            return SourceInput.of(windowInput.names(), windowInput.streams());
        }
        return scene.isEmpty() ? SourceInput.of(System.in) : SourceInput.open(scene);
    }

    /** The total size of the scene's files, or −1 for standard input (or a size that cannot be had). */
    private static long size(List<Path> scene) {
        if (scene.isEmpty()) return -1;
        long n = 0;
        for (Path p : scene) {
            try {
                n += Files.size(p);
            } catch (IOException | RuntimeException e) {
                return -1;
            }
        }
        return n;
    }

    /** An image size in pixels. */
    record Size(int width, int height) {
        /** {@code WxH}, or null if it is not an image size (the fast path's parser: no picocli class). */
        static Size parse(String value) {
            String[] parts = value.toLowerCase(java.util.Locale.ROOT).split("x");
            try {
                if (parts.length == 2) {
                    int w = Integer.parseInt(parts[0].trim()), h = Integer.parseInt(parts[1].trim());
                    if (w >= 1 && h >= 1 && (long) w * h <= 1L << 28) return new Size(w, h);
                }
            } catch (NumberFormatException ignored) {
                // not a size
            }
            return null;
        }
    }

    /** Parses {@code WxH}. */
    static final class SizeConverter implements CommandLine.ITypeConverter<Size> {
        @Override
        public Size convert(String value) {
            Size s = Size.parse(value);
            if (s != null) return s;
            throw new CommandLine.TypeConversionException("'" + value + "' is not an image size WxH"
                    + " (for example 512x512; each at least 1, at most 2^28 pixels in all)");
        }
    }

    /**
     * What {@code rt --version} says: the version and the commit rt was built from, as the
     * build wrote them into {@code rt/cli/build.properties} (pom.xml: {@code git rev-parse} at
     * build time; a build outside a git checkout says so). {@link #text()} is the one source.
     */
    public static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() { return new String[] {text()}; }

        /** {@code rt 1.0.0 (commit 0123456789ab)}, and what is known short of that. */
        public static String text() {
            java.util.Properties p = new java.util.Properties();
            try (java.io.InputStream in = Main.class.getResourceAsStream("build.properties")) {
                if (in == null) return "rt (development build: no build information)";
                p.load(in);
            } catch (IOException e) {
                return "rt (development build: no build information)";
            }
            return describe(p.getProperty("version", ""), p.getProperty("commit", ""), p.getProperty("dirty", ""));
        }

        static String describe(String version, String commit, String dirty) {
            String v = "rt " + (version.isEmpty() || version.startsWith("${") ? "(unknown version)" : version);
            if (commit.isEmpty() || commit.startsWith("${")) return v + " (built outside a git checkout: commit unknown)";
            return v + " (commit " + commit + (dirty.isEmpty() || dirty.startsWith("${") ? "" : ", with uncommitted changes") + ")";
        }

        /**
         * What picocli prints for --version, each line of {@link #getVersion} and a line end,
         * where a line is plain text; null where picocli would read a line as more (a format
         * with '%', markup with "@|").
         */
        static String plainText() {
            StringBuilder b = new StringBuilder();
            for (String line : new Version().getVersion()) {
                if (line.indexOf('%') >= 0 || line.contains("@|")) return null;
                b.append(line).append(System.lineSeparator());
            }
            return b.toString();
        }
    }
}
