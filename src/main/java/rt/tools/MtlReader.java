package rt.tools;

import java.io.IOException;
import java.io.InputStream;
import java.util.LinkedHashMap;
import java.util.Map;
import rt.math.Vec3;
import rt.parse.LineTokenizer;
import rt.scene.Material;

/**
 * Reads a Wavefront MTL file into RTS materials: {@code Kd} → k_d ({@code dm}), {@code Ka} →
 * k_a ({@code am}), {@code Ks} → k_s and {@code Ns} → p ({@code sm}), p rounded and clamped to
 * [1, 128]. A material without {@code Kd} gets 0.8 grey; without {@code Ka}, its k_d (so the
 * stage's ambient light shows its own colour); without {@code Ks}, no highlight (k_s = 0,
 * which in RTS also means no mirror reflection); without {@code Ns}, p = 32.
 *
 * <p>What RTS has no place for gets a warning with the file and line: textures ({@code map_*},
 * {@code bump}, {@code disp}, ...), transparency ({@code d} &lt; 1, {@code Tr} &gt; 0),
 * {@code illum}, {@code Ni}, {@code Tf}, emission ({@code Ke} other than black), the PBR
 * extension, colours given as {@code spectral} or {@code xyz}, and colours outside [0, 1]
 * (clamped).
 */
final class MtlReader {
    static final Vec3 DEFAULT_DIFFUSE = new Vec3(0.8, 0.8, 0.8);
    static final double DEFAULT_EXPONENT = 32;

    private final String file;
    private final Warnings warnings;
    private final Map<String, Material> materials = new LinkedHashMap<>();
    private LineTokenizer in;
    // the material being defined
    private String name;
    private Vec3 ka, kd, ks;
    private double ns;

    private MtlReader(String file, Warnings warnings) {
        this.file = file;
        this.warnings = warnings;
    }

    /** The materials of one MTL file by name, in file order; {@code file} names it in messages. */
    static Map<String, Material> read(InputStream input, String file, Warnings warnings) throws IOException {
        return new MtlReader(file, warnings).run(input);
    }

    private Map<String, Material> run(InputStream input) throws IOException {
        in = new LineTokenizer(input, 64);
        while (in.next()) {
            if (in.fieldCount() == 0 || in.byteAt(0, 0) == '#') continue;
            String keyword = in.field(0);
            if (keyword.equals("newmtl")) {
                finishMaterial();
                name = in.text(1);
                if (name.isEmpty()) warn("newmtl", "newmtl without a name; its statements are ignored");
                if (materials.containsKey(name)) warn("newmtl", "material '" + name + "' is defined again; the later definition is used");
                ka = kd = ks = null;
                ns = Double.NaN;
                continue;
            }
            if (name == null || name.isEmpty()) {
                warn("outside", keyword + " before any newmtl; ignored");
                continue;
            }
            statement(keyword);
        }
        finishMaterial();
        return materials;
    }

    private void statement(String keyword) {
        String lower = keyword.toLowerCase(java.util.Locale.ROOT);
        switch (lower) { // keywords are case-sensitive in the format, but files in the wild vary
            case "kd" -> kd = colour(keyword, kd);
            case "ka" -> ka = colour(keyword, ka);
            case "ks" -> ks = colour(keyword, ks);
            case "ns" -> {
                double v = in.fieldCount() >= 2 ? in.number(1) : Double.NaN;
                if (Double.isNaN(v)) warn("Ns", keyword + " needs a number; ignored");
                else ns = v;
            }
            case "d" -> {
                double v = in.fieldCount() >= 2 ? in.number(in.fieldCount() - 1) : Double.NaN; // "d -halo 0.5" has the value last
                if (!(v >= 1)) warn("d", "d " + in.text(1) + ": transparency cannot be mapped to RTS (surfaces are opaque); drawn opaque");
            }
            case "tr" -> {
                double v = in.fieldCount() >= 2 ? in.number(1) : Double.NaN;
                if (!(v <= 0)) warn("Tr", "Tr " + in.text(1) + ": transparency cannot be mapped to RTS (surfaces are opaque); drawn opaque");
            }
            case "ke" -> {
                Vec3 e = colour(keyword, null);
                if (e != null && !e.isZero()) warn("Ke", "Ke: emission cannot be mapped to RTS (lights are points); ignored");
            }
            case "illum" -> warn("illum", "illum " + in.text(1) + " is not mapped: RTS has one lighting model"
                    + " (Blinn-Phong, plus a mirror reflection of strength Ks)");
            case "ni" -> warn("Ni", "Ni: a refraction index cannot be mapped to RTS (no refraction); ignored");
            case "tf" -> warn("Tf", "Tf: a transmission filter cannot be mapped to RTS (surfaces are opaque); ignored");
            case "sharpness" -> warn("sharpness", "sharpness (of reflection maps) cannot be mapped to RTS; ignored");
            case "pr", "pm", "ps", "pc", "pcr", "aniso", "anisor" ->
                    warn("pbr", keyword + ": physically based parameters cannot be mapped to RTS; ignored");
            default -> {
                if (lower.startsWith("map_") || lower.equals("bump") || lower.equals("disp") || lower.equals("decal")
                        || lower.equals("refl") || lower.equals("norm")) {
                    warn("texture", keyword + ": textures cannot be mapped to RTS; ignored (the colour is Kd's)");
                } else {
                    warn("unknown statement", "unknown statement " + in.quoted(0) + "; ignored");
                }
            }
        }
    }

    /** {@code K? r g b} or {@code K? r} (grey), clamped to [0, 1]; the previous value when malformed. */
    private Vec3 colour(String keyword, Vec3 previous) {
        int n = in.fieldCount() - 1;
        if (n >= 1 && (in.field(1).equals("spectral") || in.field(1).equals("xyz"))) {
            warn(keyword, keyword + " " + in.field(1) + ": only r g b colours can be mapped to RTS; ignored");
            return previous;
        }
        double r = n >= 1 ? in.number(1) : Double.NaN;
        double g = n >= 3 ? in.number(2) : r, b = n >= 3 ? in.number(3) : r;
        if (n == 2 || Double.isNaN(r) || Double.isNaN(g) || Double.isNaN(b)) {
            warn(keyword, keyword + " needs r g b (or one grey value); ignored");
            return previous;
        }
        if (r < 0 || r > 1 || g < 0 || g > 1 || b < 0 || b > 1) {
            warn("range", keyword + " " + in.text(1) + " is outside [0, 1]; clamped");
        }
        return new Vec3(clamp01(r), clamp01(g), clamp01(b));
    }

    private void finishMaterial() {
        if (name == null || name.isEmpty()) return;
        Vec3 d = kd != null ? kd : DEFAULT_DIFFUSE;
        double p = Double.isNaN(ns) ? DEFAULT_EXPONENT : Math.rint(Math.max(1, Math.min(128, ns)));
        materials.put(name, new Material(ka != null ? ka : d, d, ks != null ? ks : Vec3.ZERO, p));
    }

    private static double clamp01(double v) { return Math.max(0, Math.min(1, v)); }

    private void warn(String kind, String text) { warnings.warn(file, in.lineNumber(), kind, text); }
}
