package rt.tools;

import java.io.IOException;
import java.io.InputStream;
import java.util.Set;
import rt.parse.LineTokenizer;

/**
 * Reads a Wavefront OBJ file in one streaming pass into an {@link ObjMesh}: {@code v}
 * positions, {@code vn} normals and {@code f} faces in any of the forms v, v/t, v//n, v/t/n,
 * with positive or negative (relative to the end) indices; a polygon of more than three
 * corners is triangulated as a fan from its first corner. {@code usemtl}, {@code mtllib}
 * and {@code s} are recorded; {@code vt}, {@code o}, {@code g} and comments carry nothing an
 * RTS scene can use and are skipped quietly. Every other statement and every malformed line
 * gets a warning with its line number (see {@link Warnings}); reading never throws on
 * input, and the rest of the file is still read.
 *
 * <p>Lines are split by the scene reader's byte tokenizer (LF or CRLF, no String per line),
 * so a model of 10⁶ faces reads in about a second.
 */
final class ObjReader {
    /** Free-form geometry and display statements of the OBJ format that an RTS mesh cannot hold. */
    private static final Set<String> UNSUPPORTED = Set.of("vp", "cstype", "deg", "bmat", "step", "curv", "curv2",
            "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con", "lod", "usemap", "maplib", "shadow_obj",
            "trace_obj", "ctech", "stech", "bevel", "c_interp", "d_interp");

    private final String file;
    private final Warnings warnings;
    private final ObjMesh mesh = new ObjMesh();
    private LineTokenizer in;
    private int material = -1, group = ObjMesh.SMOOTH_DEFAULT;
    private int[] facePos = new int[16], faceNrm = new int[16];
    private final long[] cornerValue = new long[3];
    private final boolean[] cornerGiven = new boolean[3];

    private ObjReader(String file, Warnings warnings) {
        this.file = file;
        this.warnings = warnings;
    }

    /** Reads the whole stream; {@code file} names it in messages. Only I/O failures throw. */
    static ObjMesh read(InputStream input, String file, Warnings warnings) throws IOException {
        return new ObjReader(file, warnings).run(input);
    }

    private ObjMesh run(InputStream input) throws IOException {
        in = new LineTokenizer(input, Integer.MAX_VALUE);
        while (in.next()) {
            if (in.fieldCount() == 0 || in.byteAt(0, 0) == '#') continue;
            if (in.overlong()) {
                warn("overlong", "line longer than " + (LineTokenizer.MAX_LINE >> 20) + " MiB; ignored");
                // a vertex or normal still takes its number, so that the indices after it stay right
                if (is("v")) mesh.addPosition(Double.NaN, Double.NaN, Double.NaN);
                else if (is("vn")) mesh.addNormal(Double.NaN, Double.NaN, Double.NaN);
                continue;
            }
            if (is("v")) vertex();
            else if (is("f")) face();
            else if (is("vn")) normal();
            else if (is("vt") || is("o") || is("g") || is("mg")) continue;
            else statement(in.field(0));
        }
        return mesh;
    }

    private boolean is(String keyword) {
        int n = keyword.length();
        if (in.fieldLength(0) != n) return false;
        for (int k = 0; k < n; k++) if (in.byteAt(0, k) != keyword.charAt(k)) return false;
        return true;
    }

    private void vertex() {
        int values = in.fieldCount() - 1;
        if (values < 3) {
            warn("v", "v needs x y z; the vertex is kept as undefined and faces that use it are left out");
            mesh.addPosition(Double.NaN, Double.NaN, Double.NaN);
            return;
        }
        double x = in.number(1), y = in.number(2), z = in.number(3);
        int bad = Double.isNaN(x) ? 1 : Double.isNaN(y) ? 2 : Double.isNaN(z) ? 3 : 0;
        if (bad > 0) warn("v", "v: " + in.quoted(bad) + " is not a number; faces that use this vertex are left out");
        // a fourth value is the rational weight w, 1 for polygon meshes; six values are x y z r g b
        if (values == 6) warn("vertex colour", "v: vertex colours cannot be mapped to RTS; ignored");
        mesh.addPosition(x, y, z);
    }

    private void normal() {
        double x = Double.NaN, y = Double.NaN, z = Double.NaN;
        if (in.fieldCount() >= 4) {
            x = in.number(1);
            y = in.number(2);
            z = in.number(3);
        }
        if (Double.isNaN(x) || Double.isNaN(y) || Double.isNaN(z)) {
            warn("vn", "vn needs three numbers; corners that use this normal get a computed one");
        }
        mesh.addNormal(x, y, z);
    }

    private void face() {
        int n = in.fieldCount() - 1;
        if (n < 3) {
            warn("f with fewer than three corners", "f needs at least three corners; face left out");
            return;
        }
        if (facePos.length < n) {
            facePos = new int[n];
            faceNrm = new int[n];
        }
        for (int c = 0; c < n; c++) {
            CornerProblem problem = corner(1 + c, c);
            if (problem != null) {
                warn("f: " + problem.text, "f: corner " + in.quoted(1 + c) + " " + problem.text + details(problem)
                        + "; face left out");
                return;
            }
        }
        for (int c = 1; c + 1 < n; c++) { // a fan from the first corner
            mesh.addTriangle(facePos[0], faceNrm[0], facePos[c], faceNrm[c], facePos[c + 1], faceNrm[c + 1], material, group);
        }
    }

    /** What can be wrong with a face corner; each sort gets its own first few messages. */
    private enum CornerProblem {
        FORM("is not of the form v, v/t, v//n or v/t/n"),
        NO_VERTEX("has no vertex index"),
        VERTEX_RANGE("refers to a vertex not defined"),
        VERTEX_MALFORMED("uses a vertex whose line was malformed"),
        NORMAL_RANGE("refers to a normal not defined");

        final String text;

        CornerProblem(String text) { this.text = text; }
    }

    /** The numbers behind a corner problem, for its message. */
    private String details(CornerProblem p) {
        return switch (p) {
            case VERTEX_RANGE -> " (" + cornerValue[0] + "; " + mesh.posCount + " so far)";
            case VERTEX_MALFORMED -> " (" + (resolve(cornerValue[0], mesh.posCount) + 1) + ")";
            case NORMAL_RANGE -> " (" + cornerValue[2] + "; " + mesh.nrmCount + " so far)";
            default -> "";
        };
    }

    /** Parses corner field f (v, v/t, v//n or v/t/n) into facePos[c], faceNrm[c]; the problem, or null. */
    private CornerProblem corner(int f, int c) {
        int len = in.fieldLength(f), k = 0;
        long[] value = cornerValue;
        boolean[] given = cornerGiven;
        given[0] = given[1] = given[2] = false;
        for (int part = 0; part < 3; part++) {
            boolean negative = false;
            if (k < len && (in.byteAt(f, k) == '-' || in.byteAt(f, k) == '+')) negative = in.byteAt(f, k++) == '-';
            long v = 0;
            int digits = 0;
            for (; k < len && in.byteAt(f, k) >= '0' && in.byteAt(f, k) <= '9'; k++, digits++) {
                v = Math.min(v * 10 + (in.byteAt(f, k) - '0'), Integer.MAX_VALUE); // saturates: out of range below
            }
            value[part] = negative ? -v : v;
            given[part] = digits > 0;
            if (k == len) break;
            if (in.byteAt(f, k) != '/' || part == 2) return CornerProblem.FORM;
            k++;
        }
        if (!given[0]) return CornerProblem.NO_VERTEX;
        int p = resolve(value[0], mesh.posCount);
        if (p < 0) return CornerProblem.VERTEX_RANGE;
        if (Double.isNaN(mesh.pos[3 * p]) || Double.isNaN(mesh.pos[3 * p + 1]) || Double.isNaN(mesh.pos[3 * p + 2])) {
            return CornerProblem.VERTEX_MALFORMED;
        }
        int nn = -1;
        if (given[2]) {
            nn = resolve(value[2], mesh.nrmCount);
            if (nn < 0) return CornerProblem.NORMAL_RANGE;
            if (Double.isNaN(mesh.nrm[3 * nn])) nn = -1; // a malformed vn: computed instead (warned at the vn)
        }
        facePos[c] = p;
        faceNrm[c] = nn;
        return null;
    }

    /** A 1-based index, or a negative one counted back from the end, as 0-based; −1 when out of range. */
    private static int resolve(long i, int count) {
        long z = i > 0 ? i - 1 : count + i;
        return i != 0 && z >= 0 && z < count ? (int) z : -1;
    }

    private void statement(String keyword) {
        switch (keyword) {
            case "usemtl" -> {
                String name = in.text(1);
                if (name.isEmpty()) warn("usemtl", "usemtl without a name; the faces that follow get no material of their own");
                material = name.isEmpty() ? -1 : mesh.material(name, in.lineNumber());
            }
            case "mtllib" -> {
                if (in.fieldCount() < 2) warn("mtllib", "mtllib without a file name; ignored");
                else {
                    mesh.mtllibs.add(in.text(1));
                    mesh.mtllibLines.add(in.lineNumber());
                }
            }
            case "s" -> {
                String g = in.fieldCount() >= 2 ? in.field(1) : "off";
                if (g.equals("off") || g.equals("0")) group = ObjMesh.FLAT;
                else {
                    long v = in.nonNegativeInteger(1);
                    if (v < 0) {
                        warn("s", "s: smoothing group " + in.quoted(1) + " is not a number or off; faces stay smooth");
                        group = ObjMesh.SMOOTH_DEFAULT;
                    } else {
                        group = (int) Math.min(v, Integer.MAX_VALUE);
                    }
                }
            }
            case "l", "p" -> warn(keyword, keyword + ": " + (keyword.equals("l") ? "lines" : "points")
                    + " have no surface to render; ignored");
            default -> {
                if (UNSUPPORTED.contains(keyword)) warn(keyword, keyword + ": free-form geometry is not supported; ignored");
                else warn("unknown statement", "unknown statement " + in.quoted(0) + "; ignored");
            }
        }
    }

    private void warn(String kind, String text) { warnings.warn(file, in.lineNumber(), kind, text); }
}
