import java.awt.image.BufferedImage;
import javax.imageio.ImageIO;

/** The JVM floor: a trivial program that writes an empty 512×512 PNG with ImageIO to standard output. */
public class Floor {
    public static void main(String[] args) throws Exception {
        ImageIO.write(new BufferedImage(512, 512, BufferedImage.TYPE_INT_RGB), "png", System.out);
    }
}
