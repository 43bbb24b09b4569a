package rt.compare;

import java.io.IOException;
import rt.render.Image;

/** Takes the heat map of each pair that has one (both images read, same size). */
public interface HeatSink {
    void accept(Pair pair, Image heat) throws IOException;
}
