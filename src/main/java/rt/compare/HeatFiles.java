package rt.compare;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import rt.render.Image;

/**
 * {@code --heat}: the heat maps as PNG files. {@code target} is a folder (made if missing) that
 * receives {@code NAME.png} per pair, or, when comparing two files, may be the PNG file itself.
 */
public final class HeatFiles implements HeatSink {
    private final Path target;
    private final boolean folder;

    public HeatFiles(Path target, boolean folderMode) {
        this.target = target;
        this.folder = folderMode || Files.isDirectory(target);
    }

    @Override
    public void accept(Pair pair, Image heat) throws IOException {
        ImageFiles.write(heat, folder ? target.resolve(pair.name() + ".png") : target);
    }
}
