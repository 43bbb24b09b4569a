package rt.tools;

import java.io.IOException;

/**
 * Converts an OBJ model to a bare RTS mesh, in the model's own units: vertices and
 * triangles behind {@code rv 0} (indices from 0, so it can be appended to any scene), with
 * the OBJ's materials where its MTL files are found; faces without a material take whatever
 * material is current where the mesh is appended (they come first). See {@link Stage} for a
 * complete scene around the model.
 */
final class ObjToRts {
    private ObjToRts() {}

    static void write(ObjModel model, String source, SceneText s, Warnings warnings) throws IOException {
        RtsMesh rts = new RtsMesh(model.mesh(), model.materials(), new double[3], 1, s.decimals());
        if (rts.degenerate > 0) warnings.note(source + ": " + rts.degenerate + " triangle(s) without area left out");
        s.line("## converted from OBJ " + source.replaceAll("\\p{Cntrl}", "?") + ": " + rts.triangleCount + " triangles");
        rts.write(s, null);
    }
}
