package rt.tools;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import rt.scene.Material;

/**
 * An OBJ file with its materials: the mesh, stood up on the chosen axis, and for each of
 * its {@code usemtl} names the RTS material from the {@code mtllib} files found beside it
 * (null where none is found: those faces get a default, with a warning).
 */
record ObjModel(ObjMesh mesh, Material[] materials) {
    /**
     * Reads {@code obj} and the MTL files it names. I/O failures of the OBJ itself throw;
     * everything else is a warning. {@code fallback} names, in those warnings, what faces
     * without a known material get.
     */
    static ObjModel load(Path obj, ObjMesh.Axis up, Warnings warnings, String fallback) throws IOException {
        String name = obj.toString();
        ObjMesh mesh;
        try (InputStream in = new BufferedInputStream(Files.newInputStream(obj), 1 << 16)) {
            mesh = ObjReader.read(in, name, warnings);
        }
        mesh.standUp(up);
        return new ObjModel(mesh, materials(mesh, obj, warnings, fallback));
    }

    private static Material[] materials(ObjMesh mesh, Path obj, Warnings warnings, String fallback) {
        String name = obj.toString();
        Map<String, Material> library = new HashMap<>();
        List<String> found = new ArrayList<>();
        for (int i = 0; i < mesh.mtllibs.size(); i++) {
            int line = mesh.mtllibLines.get(i);
            for (String file : files(obj, mesh.mtllibs.get(i))) {
                Path mtl = beside(obj, file);
                if (mtl == null || !Files.isRegularFile(mtl)) {
                    warnings.warn(name, line, "mtllib", "mtllib: " + (mtl == null ? file : mtl)
                            + " is not found beside the OBJ; faces with its materials get " + fallback);
                    continue;
                }
                try (InputStream in = new BufferedInputStream(Files.newInputStream(mtl))) {
                    MtlReader.read(in, mtl.toString(), warnings).forEach(library::putIfAbsent);
                    found.add(mtl.toString());
                } catch (IOException e) {
                    warnings.warn(name, line, "mtllib", "mtllib: cannot read " + mtl + " (" + e.getMessage()
                            + "); faces with its materials get " + fallback);
                }
            }
        }
        Material[] materials = new Material[mesh.materialNames.size()];
        for (int m = 0; m < materials.length; m++) {
            materials[m] = library.get(mesh.materialNames.get(m));
            if (materials[m] == null) {
                warnings.warn(name, mesh.materialLines.get(m), "usemtl", "usemtl: no material '" + mesh.materialNames.get(m)
                        + "' in " + (found.isEmpty() ? "any MTL file found" : String.join(", ", found))
                        + "; its faces get " + fallback);
            }
        }
        return materials;
    }

    /**
     * The files an {@code mtllib} line names: its whole text when that is a file beside the
     * OBJ (a name with spaces), else its fields, each one file (the format allows several).
     */
    private static List<String> files(Path obj, String text) {
        Path whole = beside(obj, text);
        if (whole != null && Files.isRegularFile(whole)) return List.of(text);
        return List.of(text.trim().split("[ \t]+"));
    }

    /** {@code file} relative to the OBJ's folder; Windows separators accepted. Null for a name that is no path. */
    private static Path beside(Path obj, String file) {
        try {
            Path folder = obj.getParent() != null ? obj.getParent() : Path.of("");
            Path p = folder.resolve(file);
            if (!Files.exists(p) && file.indexOf('\\') >= 0) p = folder.resolve(file.replace('\\', '/'));
            return p;
        } catch (InvalidPathException e) {
            return null;
        }
    }
}
