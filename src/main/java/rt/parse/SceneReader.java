package rt.parse;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import rt.math.Affine;
import rt.math.Vec3;
import rt.scene.DoubleChunks;
import rt.scene.IntChunks;
import rt.scene.IntRuns;
import rt.scene.Material;
import rt.scene.Plane;
import rt.scene.Scene;
import rt.scene.Settings;
import rt.scene.Sphere;
import rt.scene.Surface;
import rt.scene.Vertices;

/**
 * Reads an RTS scene in one streaming pass (RTS-SPEC §1–§4). Every line is checked as it
 * is read; references to vertices and models are resolved once the input has ended, by
 * {@link SceneResolver}. Bad lines are reported and skipped: reading never throws on input.
 */
public final class SceneReader {
    private final Diagnostics diagnostics = new Diagnostics();
    private LineTokenizer in;

    // vertices, six doubles each
    private final DoubleChunks vertexData = new DoubleChunks();
    private final double[] vertexFields = new double[6];
    private int vertexCount;
    /** Added to every vertex index written in the input after an {@code rv} line: n − i. */
    private long indexShift;

    private Material material = Material.DEFAULT;
    /** The materials triangles use, in order first used: {@link #material} is at {@link #materialIndex}, or −1 if not yet there. */
    private final List<Material> triangleMaterials = new ArrayList<>();
    private int materialIndex = -1;
    private Settings settings = Settings.DEFAULT;
    private Affine cmt = Affine.IDENTITY;
    /** The CMT before each still-active tx/rx/hx, most recent first: {@code ux} pops it. */
    private final Deque<Affine> undo = new ArrayDeque<>();

    private final ModelDefinition topLevel = new ModelDefinition(null, 0);
    private ModelDefinition open; // the model being defined, or null
    private final Map<String, ModelDefinition> models = new HashMap<>();
    private final List<ModelDefinition> allModels = new ArrayList<>();

    private final List<SceneResolver.LightRef> lights = new ArrayList<>();
    private final List<SceneResolver.CameraRef> cameras = new ArrayList<>();

    private SceneReader() {}

    /** Reads a whole input stream; its lines are named {@code rts:LINE}. I/O failures are the only exceptions. */
    public static ReadResult read(InputStream input) throws IOException {
        return read(input, ChunkReader.DEFAULT_CHUNK, Runtime.getRuntime().availableProcessors(), ChunkReader.NO_PROGRESS);
    }

    /** Reads named sources (files) as one input; the result places every line in its own file. */
    public static ReadResult read(SourceInput input) throws IOException { return read(input, null); }

    /**
     * {@link #read(SourceInput)}, telling {@code progress} (when not null) how many bytes have
     * been read so far, from time to time, on the calling thread.
     */
    public static ReadResult read(SourceInput input, java.util.function.LongConsumer progress) throws IOException {
        ChunkReader.Progress p = progress == null ? ChunkReader.NO_PROGRESS : new ChunkReader.Progress() {
            @Override public void read(long bytes) { progress.accept(bytes); }
        };
        ReadResult r = read(input, ChunkReader.DEFAULT_CHUNK, Runtime.getRuntime().availableProcessors(), p);
        return new ReadResult(r.scene(), r.diagnostics(), r.lines(), input.map());
    }

    /** Reads scene text (tests, tools). */
    public static ReadResult read(String text) {
        try {
            return read(new ByteArrayInputStream(text.getBytes(StandardCharsets.UTF_8)));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /**
     * Reads the input in chunks of about {@code chunkSize} bytes parsed on {@code threads}
     * threads (tests choose small chunks, to put a chunk boundary everywhere).
     */
    static ReadResult read(InputStream input, int chunkSize, int threads, ChunkReader.Progress progress) throws IOException {
        SceneReader r = new SceneReader();
        r.in = new LineTokenizer(MAX_FIELDS);
        ChunkReader chunks = new ChunkReader(input, chunkSize, threads, progress);
        chunks.run(new ChunkReader.Sink() {
            @Override public void take(ChunkParser chunk, int firstLine) { r.merge(chunk, firstLine); }
        });
        return r.finish(r.lines);
    }

    /**
     * Reads the input line by line on the calling thread: the reader as it was before the
     * chunked one, kept as the reference that tests hold the chunked reader to.
     */
    static ReadResult readSequential(InputStream input) throws IOException {
        SceneReader r = new SceneReader();
        r.in = new LineTokenizer(input);
        while (r.in.next()) r.lineRead();
        return r.finish(r.in.lineNumber());
    }

    private static final int MAX_FIELDS = 64;
    /** Lines taken so far by {@link #merge}. */
    private int lines;

    private ReadResult finish(int lastLine) {
        if (open != null) {
            diagnostics.error(open.line, "model '" + open.name + "' is not closed by 'eo' before the end of the input;"
                    + " it is closed there, visible");
            closeModel(false);
        }
        Scene scene = new SceneResolver(diagnostics, new Vertices(vertexData, vertexCount), triangleMaterials,
                topLevel, allModels, models, lights, cameras, settings).resolve();
        return new ReadResult(scene, diagnostics.sorted(), lastLine);
    }

    /** The line the tokenizer holds, at its place in the input. */
    private void lineRead() {
        if (in.fieldCount() == 0 || in.isComment()) return;
        if (in.overlong()) {
            diagnostics.warning(in.lineNumber(), "line longer than " + (LineTokenizer.MAX_LINE >> 20) + " MiB; line ignored");
            return;
        }
        readLine();
    }

    /**
     * Takes one parsed chunk, whose lines start at line {@code firstLine} of the input: its
     * vertices and triangles in their order among its other lines, which are read here as
     * the line-by-line reader reads them. Chunks come in input order, so the state that
     * vertices and triangles depend on (the vertex count, the {@code rv} shift, the open
     * model, the CMT and the material) is the state at their lines.
     */
    private void merge(ChunkParser c, int firstLine) {
        int base = firstLine - 1, v = 0, t = 0, o = 0;
        for (int k = 0; k < c.eventCount; k++) {
            int e = c.events[k], n = e >>> 2;
            switch (e & 3) {
                case ChunkParser.VERTICES -> {
                    vertexData.addAll(c.vertices, 6 * v, 6 * n);
                    vertexCount += n;
                    v += n;
                }
                case ChunkParser.TRIANGLES -> {
                    triangles(c, t, n, base);
                    t += n;
                }
                default -> {
                    in.load(c.otherBytes, c.otherStart[o], c.otherEnd[o], base + c.otherLine[o]);
                    o++;
                    lineRead();
                }
            }
        }
        lines += c.lines;
    }

    /**
     * Triangles from..from+n−1 of chunk c, plain {@code ts} lines (three indices below 2³¹),
     * read as {@link #triangle} reads them: each index shifted by the current {@code rv}.
     */
    private void triangles(ChunkParser c, int from, int n, int base) {
        TriangleLines into = null;
        int[] corners = c.corners, lineOf = c.triangleLines;
        long shift = indexShift;
        if (n > 1) {
            // the common case: no index shifts below 0 or beyond an int, so all of them are kept as they are
            int lo = Integer.MAX_VALUE, hi = 0;
            for (int i = 3 * from; i < 3 * (from + n); i++) {
                lo = Math.min(lo, corners[i]);
                hi = Math.max(hi, corners[i]);
            }
            if (lo + shift >= 0 && hi + shift <= Integer.MAX_VALUE) {
                if (materialIndex < 0) {
                    materialIndex = triangleMaterials.size();
                    triangleMaterials.add(material);
                }
                (open != null ? open : topLevel).triangles(cmt).addAll(corners, lineOf, from, n, (int) shift, materialIndex, base);
                return;
            }
        }
        for (int i = from; i < from + n; i++) {
            int line = base + lineOf[i];
            long a = corners[3 * i] + shift, b = corners[3 * i + 1] + shift, d = corners[3 * i + 2] + shift;
            if (a < 0 || b < 0 || d < 0) {
                int f = a < 0 ? 1 : b < 0 ? 2 : 3;
                belowZero(line, "ts", corners[3 * i + f - 1], f == 1 ? a : f == 2 ? b : d);
                continue;
            }
            if (into == null) {
                if (materialIndex < 0) {
                    materialIndex = triangleMaterials.size();
                    triangleMaterials.add(material);
                }
                into = (open != null ? open : topLevel).triangles(cmt);
            }
            into.add(clampIndex(a), clampIndex(b), clampIndex(d), materialIndex, line);
        }
    }

    private void readLine() {
        int line = in.lineNumber();
        if (in.fieldLength(0) != 2) {
            unknown(line);
            return;
        }
        switch (type(in.byteAt(0, 0), in.byteAt(0, 1))) {
            case 'v' << 8 | 'v' -> vertex(line);
            case 'a' << 8 | 'm' -> colourLine(line, "am", 0);
            case 'd' << 8 | 'm' -> colourLine(line, "dm", 1);
            case 's' << 8 | 'm' -> specular(line);
            case 't' << 8 | 's' -> triangle(line);
            case 's' << 8 | 's' -> sphere(line);
            case 'p' << 8 | 's' -> plane(line);
            case 's' << 8 | 'e' -> settings(line);
            case 'p' << 8 | 'l' -> light(line, false);
            case 'd' << 8 | 'l' -> light(line, true);
            case 'c' << 8 | 'c' -> camera(line);
            case 't' << 8 | 'x' -> translate(line);
            case 'r' << 8 | 'x' -> rotate(line);
            case 'h' << 8 | 'x' -> matrix(line);
            case 'u' << 8 | 'x' -> undoTransform(line);
            case 'i' << 8 | 'x' -> clearTransform(line);
            case 's' << 8 | 'o' -> startModel(line);
            case 'e' << 8 | 'o' -> endModel(line);
            case 'i' << 8 | 'o' -> instance(line);
            case 'r' << 8 | 'v' -> rebase(line);
            default -> unknown(line);
        }
    }

    /** The two bytes of a line type as one int, so the dispatch allocates nothing. */
    private static int type(byte a, byte b) {
        return ((a & 0xff) << 8) | (b & 0xff);
    }

    private void unknown(int line) {
        diagnostics.warning(line, "unknown line type " + in.quoted(0) + "; line ignored");
    }

    // ---- field checks ---------------------------------------------------------------------

    /** Checks the field count: too few → warning and false; extra → warning and true. */
    private boolean arity(int line, String type, int wanted, String fields) {
        int have = in.fieldCount() - 1;
        if (have < wanted) {
            diagnostics.warning(line, type + " needs " + wanted + " field" + (wanted == 1 ? "" : "s")
                    + (fields.isEmpty() ? "" : " (" + fields + ")") + ", found " + have + "; line ignored");
            return false;
        }
        if (have > wanted) {
            diagnostics.warning(line, type + ": " + (have - wanted) + " extra field" + (have - wanted == 1 ? "" : "s")
                    + " ignored");
        }
        return true;
    }

    /** Fields 1..count as numbers, or null (with a warning) if one is not a finite number. */
    private double[] numbers(int line, String type, int count) {
        double[] v = new double[count];
        return numbers(line, type, v, count) ? v : null;
    }

    /** Fields 1..count as numbers into v[0..count), or false (with a warning) if one is not a finite number. */
    private boolean numbers(int line, String type, double[] v, int count) {
        for (int f = 1; f <= count; f++) {
            v[f - 1] = in.number(f);
            if (Double.isNaN(v[f - 1])) {
                diagnostics.warning(line, type + ": field " + f + " " + in.quoted(f)
                        + " is not a finite decimal number; line ignored");
                return false;
            }
        }
        return true;
    }

    /**
     * Field f as a vertex index written in the input, shifted by the current {@code rv}:
     * the stored index, or −1 (with a message) if it is malformed or shifts below zero.
     */
    private long vertexIndex(int line, String type, int f) {
        long written = in.nonNegativeInteger(f);
        if (written < 0) {
            diagnostics.warning(line, type + ": field " + f + " " + in.quoted(f)
                    + " is not a non-negative integer vertex index; line ignored");
            return -1;
        }
        long stored = written + indexShift;
        if (indexShift > 0 && stored < written) stored = Long.MAX_VALUE; // overflow: certainly out of range
        if (stored < 0) {
            belowZero(line, type, written, stored);
            return -1;
        }
        return stored;
    }

    private void belowZero(int line, String type, long written, long stored) {
        diagnostics.error(line, type + ": vertex index " + written + " is " + stored + " after the rv rebase, below 0; line ignored");
    }

    private double clampUnit(int line, String type, String what, double v) {
        if (v >= 0 && v <= 1) return v;
        double c = Math.max(0, Math.min(1, v));
        diagnostics.warning(line, type + ": " + what + " " + fmt(v) + " is outside [0, 1]; clamped to " + fmt(c));
        return c;
    }

    static String fmt(double v) {
        if (v == Math.rint(v) && Math.abs(v) < 1e15) return Long.toString((long) v);
        return Double.toString(v);
    }

    // ---- vertices and materials -------------------------------------------------------------

    private void vertex(int line) {
        if (!arity(line, "vv", 6, "x y z dx dy dz")) return;
        if (!numbers(line, "vv", vertexFields, 6)) return; // ignored: later vertices keep their input order
        for (int k = 0; k < 6; k++) vertexData.add(vertexFields[k]);
        vertexCount++;
    }

    private Vec3 colour(int line, String type, double[] v) {
        return new Vec3(clampUnit(line, type, "red", v[0]), clampUnit(line, type, "green", v[1]),
                clampUnit(line, type, "blue", v[2]));
    }

    private void colourLine(int line, String type, int which) {
        if (!arity(line, type, 3, "r g b")) return;
        double[] v = numbers(line, type, 3);
        if (v == null) return;
        Vec3 c = colour(line, type, v);
        setMaterial(which == 0 ? material.withAmbient(c, line) : material.withDiffuse(c, line));
    }

    private void setMaterial(Material m) {
        material = m;
        materialIndex = -1;
    }

    private void specular(int line) {
        if (!arity(line, "sm", 4, "r g b p")) return;
        double[] v = numbers(line, "sm", 4);
        if (v == null) return;
        double p = v[3];
        if (!(p >= 1 && p <= 128)) {
            double c = Math.max(1, Math.min(128, p));
            diagnostics.warning(line, "sm: exponent " + fmt(p) + " is outside [1, 128]; clamped to " + fmt(c));
            p = c;
        }
        setMaterial(material.withSpecular(colour(line, "sm", v), p, line));
    }

    // ---- surfaces -------------------------------------------------------------------------

    private void addSurface(Surface s) {
        (open != null ? open : topLevel).surfaces.add(s);
    }

    private void triangle(int line) {
        if (!arity(line, "ts", 3, "i j k")) return;
        long i = vertexIndex(line, "ts", 1);
        if (i < 0) return;
        long j = vertexIndex(line, "ts", 2);
        if (j < 0) return;
        long k = vertexIndex(line, "ts", 3);
        if (k < 0) return;
        if (materialIndex < 0) {
            materialIndex = triangleMaterials.size();
            triangleMaterials.add(material);
        }
        (open != null ? open : topLevel).triangles(cmt).add(clampIndex(i), clampIndex(j), clampIndex(k), materialIndex, line);
    }

    private void sphere(int line) {
        if (!arity(line, "ss", 1, "i")) return;
        long i = vertexIndex(line, "ss", 1);
        if (i >= 0) addSurface(new Sphere(clampIndex(i), cmt, material, line));
    }

    private void plane(int line) {
        if (!arity(line, "ps", 1, "i")) return;
        long i = vertexIndex(line, "ps", 1);
        if (i >= 0) addSurface(new Plane(clampIndex(i), cmt, material, line));
    }

    /** An index too large for an int is certainly out of range; keep it so at resolution. */
    private static int clampIndex(long i) { return (int) Math.min(i, Integer.MAX_VALUE); }

    // ---- settings, lights, camera -----------------------------------------------------------

    private void settings(int line) {
        if (!arity(line, "se", 5, "d s a m I")) return;
        Boolean d = flag(line, "se", 1, 'd'), s = flag(line, "se", 2, 's'), a = flag(line, "se", 3, 'a');
        if (d == null || s == null || a == null) return;
        long m = in.nonNegativeInteger(4);
        if (m < 0) {
            diagnostics.warning(line, "se: mirror depth " + in.quoted(4) + " is not a non-negative integer; line ignored");
            return;
        }
        double intensity = in.number(5);
        if (Double.isNaN(intensity)) {
            diagnostics.warning(line, "se: ambient intensity " + in.quoted(5) + " is not a finite decimal number;"
                    + " line ignored");
            return;
        }
        settings = new Settings(d, s, a, m, clampUnit(line, "se", "ambient intensity", intensity));
    }

    /** A one-character flag: 'x'/'X' is off, anything else on; null (warned) if not one character. */
    private Boolean flag(int line, String type, int f, char letter) {
        if (in.fieldLength(f) != 1) {
            diagnostics.warning(line, type + ": flag " + in.quoted(f) + " should be '" + letter + "' or 'x';"
                    + " line ignored");
            return null;
        }
        char c = (char) (in.byteAt(f, 0) & 0xff);
        if (c == 'x' || c == 'X') return false;
        if (c != letter) {
            diagnostics.warning(line, type + ": flag " + in.quoted(f) + " is neither '" + letter + "' nor 'x';"
                    + " taken as on");
        }
        return true;
    }

    private void light(int line, boolean directional) {
        String type = directional ? "dl" : "pl";
        if (!arity(line, type, 2, "i I")) return;
        long i = vertexIndex(line, type, 1);
        if (i < 0) return;
        double intensity = in.number(2);
        if (Double.isNaN(intensity)) {
            diagnostics.warning(line, type + ": intensity " + in.quoted(2) + " is not a finite decimal number;"
                    + " line ignored");
            return;
        }
        intensity = clampUnit(line, type, "intensity", intensity);
        lights.add(new SceneResolver.LightRef(clampIndex(i), intensity, directional, line));
    }

    private void camera(int line) {
        if (!arity(line, "cc", 1, "i")) return;
        long i = vertexIndex(line, "cc", 1);
        if (i >= 0) cameras.add(new SceneResolver.CameraRef(clampIndex(i), line));
    }

    // ---- transforms -----------------------------------------------------------------------

    private void multiply(Affine t) {
        undo.push(cmt);
        cmt = cmt.times(t);
    }

    private void translate(int line) {
        if (!arity(line, "tx", 3, "x y z")) return;
        double[] v = numbers(line, "tx", 3);
        if (v != null) multiply(Affine.translation(v[0], v[1], v[2]));
    }

    private void rotate(int line) {
        if (!arity(line, "rx", 3, "rx ry rz")) return;
        double[] v = numbers(line, "rx", 3);
        if (v != null) multiply(Affine.eulerRotation(v[0], v[1], v[2]));
    }

    private void matrix(int line) {
        if (!arity(line, "hx", 12, "rows 1-3 of a 4x4 matrix")) return;
        double[] v = numbers(line, "hx", 12);
        if (v != null) multiply(Affine.of(v));
    }

    private void undoTransform(int line) {
        arity(line, "ux", 0, "");
        // C·T⁻¹ is exactly the CMT before T was multiplied on; restoring it also works for a
        // singular T, which has no inverse.
        if (!undo.isEmpty()) cmt = undo.pop();
    }

    private void clearTransform(int line) {
        arity(line, "ix", 0, "");
        cmt = Affine.IDENTITY;
        undo.clear();
    }

    // ---- models ---------------------------------------------------------------------------

    private boolean validName(int f) {
        int len = in.fieldLength(f);
        for (int k = 0; k < len; k++) {
            int c = in.byteAt(f, k) & 0xff;
            boolean letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
            boolean later = letter || (c >= '0' && c <= '9') || c == '-';
            if (k == 0 ? !letter : !later) return false;
        }
        return len > 0;
    }

    private String name(int line, String type) {
        if (!arity(line, type, 1, "name")) return null;
        if (!validName(1)) {
            diagnostics.warning(line, type + ": " + in.quoted(1) + " is not a model name (a letter or _, then"
                    + " letters, digits, _ or -); line ignored");
            return null;
        }
        return in.field(1);
    }

    private void startModel(int line) {
        if (open != null) {
            // checked before the name so a nested 'so' is always reported as what it is
            diagnostics.error(line, "so: model '" + open.name + "' (line " + open.line + ") is still open;"
                    + " models cannot be nested, line ignored", open.line);
            return;
        }
        String name = name(line, "so");
        if (name == null) return;
        open = new ModelDefinition(name, line);
        ModelDefinition earlier = models.putIfAbsent(name, open);
        if (earlier != null) {
            diagnostics.error(line, "so: model '" + name + "' is already defined at line " + earlier.line
                    + "; this definition cannot be instanced by name", earlier.line);
        }
        allModels.add(open);
    }

    private void endModel(int line) {
        if (open == null) {
            diagnostics.error(line, "eo without a matching so; line ignored");
            return;
        }
        boolean hidden = false;
        if (in.fieldCount() > 2) diagnostics.warning(line, "eo: " + (in.fieldCount() - 2) + " extra field(s) ignored");
        if (in.fieldCount() >= 2) {
            Boolean h = flag(line, "eo", 1, 'h');
            hidden = h == null || h; // a malformed flag: hide, as the author wrote something there
        }
        closeModel(hidden);
    }

    private void closeModel(boolean hidden) {
        open.hidden = hidden;
        if (!hidden) topLevel.instances.add(new SceneResolver.InstanceRef(null, open, Affine.IDENTITY, open.line));
        open = null;
    }

    private void instance(int line) {
        String name = name(line, "io");
        if (name == null) return;
        (open != null ? open : topLevel).instances.add(new SceneResolver.InstanceRef(name, null, cmt, line));
    }

    private void rebase(int line) {
        if (!arity(line, "rv", 1, "i")) return;
        long i = in.nonNegativeInteger(1);
        if (i < 0) {
            diagnostics.warning(line, "rv: " + in.quoted(1) + " is not a non-negative integer; line ignored");
            return;
        }
        indexShift = vertexCount - i;
    }

    /** A model (or the top level) as read: surfaces with raw indices, instances by name. */
    static final class ModelDefinition {
        final String name;
        final int line;
        boolean hidden;
        /** Spheres and planes. */
        final List<Surface> surfaces = new ArrayList<>();
        /** Triangles by CMT (equal transforms share one), in the order first met. */
        final Map<Affine, TriangleLines> triangles = new LinkedHashMap<>();
        private TriangleLines lastTriangles; // consecutive triangles mostly share one CMT object
        final List<SceneResolver.InstanceRef> instances = new ArrayList<>();

        ModelDefinition(String name, int line) {
            this.name = name;
            this.line = line;
        }

        TriangleLines triangles(Affine cmt) {
            if (lastTriangles != null && lastTriangles.transform == cmt) return lastTriangles;
            TriangleLines t = triangles.get(cmt);
            if (t == null) triangles.put(cmt, t = new TriangleLines(cmt));
            return lastTriangles = t;
        }
    }

    /** The {@code ts} lines of one model under one CMT, as read: raw vertex indices, not yet checked. */
    static final class TriangleLines {
        final Affine transform;
        final IntChunks corners = new IntChunks();
        final IntRuns materials = new IntRuns(0), lines = new IntRuns(1);

        TriangleLines(Affine transform) { this.transform = transform; }

        /** Triangles from..from+n−1 of a parsed chunk, indices plus {@code shift}, lines plus {@code lineBase}. */
        void addAll(int[] corners, int[] lineOf, int from, int n, int shift, int material, int lineBase) {
            this.corners.addShifted(corners, 3 * from, 3 * n, shift);
            for (int i = from; i < from + n; i++) {
                materials.add(material);
                lines.add(lineBase + lineOf[i]);
            }
        }

        void add(int a, int b, int c, int material, int line) {
            corners.add(a);
            corners.add(b);
            corners.add(c);
            materials.add(material);
            lines.add(line);
        }
    }
}
