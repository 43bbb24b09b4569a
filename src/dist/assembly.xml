<?xml version="1.0" encoding="UTF-8"?>
<!-- target/rt-VERSION.tar.gz (mvn -B -Pdist package): the installable rt. Unpacked anywhere,
     bin/rt linked onto the PATH, `rt < scene.rts > out.png` works from any folder. -->
<assembly xmlns="http://maven.apache.org/ASSEMBLY/2.2.0"
          xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
          xsi:schemaLocation="http://maven.apache.org/ASSEMBLY/2.2.0 https://maven.apache.org/xsd/assembly-2.2.0.xsd">
  <id>dist</id>
  <formats>
    <format>tar.gz</format>
  </formats>
  <baseDirectory>rt-${project.version}</baseDirectory>
  <files>
    <file>
      <source>src/dist/bin/rt</source>
      <outputDirectory>bin</outputDirectory>
      <fileMode>0755</fileMode>
      <lineEnding>unix</lineEnding>
    </file>
    <file>
      <source>${project.build.directory}/rt.jar</source>
      <outputDirectory>lib</outputDirectory>
    </file>
    <file>
      <source>${project.build.directory}/dist/man/rt.1</source>
      <outputDirectory>share/man/man1</outputDirectory>
    </file>
    <file>
      <source>${project.build.directory}/dist/completion/rt</source>
      <outputDirectory>share/bash-completion/completions</outputDirectory>
    </file>
    <!-- what the launcher's training run renders to make its class-data archive -->
    <file>
      <source>scenes/showcase.rts</source>
      <outputDirectory>share/rt</outputDirectory>
      <destName>training.rts</destName>
    </file>
    <file>
      <source>README.md</source>
    </file>
    <file>
      <source>LICENSE</source>
    </file>
  </files>
</assembly>
