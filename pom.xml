<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>dev.rt</groupId>
  <artifactId>rt</artifactId>
  <version>1.0.0</version>
  <packaging>jar</packaging>
  <name>rt</name>
  <description>A fast, accurate Whitted-style ray tracer for the RTS scene format</description>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <junit.version>5.14.2</junit.version>
    <assertj.version>3.27.7</assertj.version>
    <picocli.version>4.7.7</picocli.version>
    <jqwik.version>1.9.3</jqwik.version>
    <xchart.version>3.8.8</xchart.version>
    <jackson.version>2.23.0</jackson.version>
  </properties>

  <dependencies>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>${picocli.version}</version>
    </dependency>
    <!-- numbers the hand-written fast path cannot take (many digits, exponents), without a String: Lemire 2021 -->
    <dependency>
      <groupId>ch.randelshofer</groupId>
      <artifactId>fastdoubleparser</artifactId>
      <version>2.0.1</version>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.assertj</groupId>
      <artifactId>assertj-core</artifactId>
      <version>${assertj.version}</version>
      <scope>test</scope>
    </dependency>
    <!-- tests read the explanation's JSON back with a real parser (rt writes it with its own few lines) -->
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
      <version>${jackson.version}</version>
      <scope>test</scope>
    </dependency>
    <!-- property-based fuzzing of the reader -->
    <dependency>
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
      <version>${jqwik.version}</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
      </resource>
      <!-- rt/cli/build.properties: the version and commit that rt prints for its version option (Main.Version) -->
      <resource>
        <directory>src/main/build-info</directory>
        <filtering>true</filtering>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <compilerArgs>
            <!-- "a" + b as StringBuilder calls, not invokedynamic: the first indy string
                 concatenation of a run costs 10-20 ms of bootstrap (docs/performance.md) -->
            <arg>-XDstringConcat=inline</arg>
          </compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <!-- the help text without starting picocli: picocli renders it into a resource at build time (rt.cli.HelpText) -->
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <version>3.5.0</version>
        <executions>
          <execution>
            <id>help-text</id>
            <phase>process-classes</phase>
            <goals><goal>java</goal></goals>
            <configuration>
              <mainClass>rt.cli.HelpText</mainClass>
              <arguments><argument>${project.build.outputDirectory}/rt/cli</argument></arguments>
              <classpathScope>compile</classpathScope>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.2</version>
        <!-- no forced java.awt.headless: the window test needs the display when there is one
             (DISPLAY set, e.g. Xvfb); without DISPLAY the JVM is headless by itself and it is skipped -->
        <configuration>
          <systemPropertyVariables>
            <!-- the tests explain pixels in the same JVM as they render: the tracer's probe hooks compiled in -->
            <rt.probes>true</rt.probes>
          </systemPropertyVariables>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
        <configuration>
          <archive>
            <manifest>
              <mainClass>rt.cli.Main</mainClass>
              <addDefaultImplementationEntries>true</addDefaultImplementationEntries>
            </manifest>
          </archive>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <version>3.6.0</version>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <finalName>rt</finalName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>META-INF/versions/9/module-info.class</exclude>
                    <exclude>META-INF/versions/*/module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- rt.jar rewritten with stored (uncompressed) entries and no folder entries: at each
             start the JVM scans the central directory (one entry fewer per folder) and inflates
             each class it loads; -6 % of the main thread's instructions on the empty scene
             (docs/performance.md, Start-up). The manifest stays the first entry. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-antrun-plugin</artifactId>
        <version>3.1.0</version>
        <executions>
          <!-- The commit rt is built from, for its version option: git at build time, into the properties rt.commit
               and rt.dirty (non-empty: uncommitted changes to tracked files). Only where this folder is a
               git checkout itself (its own .git, a folder or a worktree's file): a source tree unpacked
               inside some other repository must not take that one's commit. Without git, or outside a
               checkout, the properties stay unset and rt says it was built outside a git checkout. -->
          <execution>
            <id>commit</id>
            <phase>initialize</phase>
            <goals><goal>run</goal></goals>
            <configuration>
              <exportAntProperties>true</exportAntProperties>
              <target xmlns:if="ant:if">
                <available file="${basedir}/.git" property="rt.checkout"/>
                <exec if:set="rt.checkout" executable="git" dir="${basedir}" outputproperty="rt.commit" errorproperty="rt.git.error"
                      failifexecutionfails="false" failonerror="false">
                  <arg line="rev-parse --short=12 HEAD"/>
                </exec>
                <exec if:set="rt.checkout" executable="git" dir="${basedir}" outputproperty="rt.git.status" errorproperty="rt.git.error2"
                      failifexecutionfails="false" failonerror="false">
                  <arg line="status --porcelain --untracked-files=no"/>
                </exec>
                <condition property="rt.dirty" value="yes">
                  <and>
                    <isset property="rt.git.status"/>
                    <length string="${rt.git.status}" when="greater" length="0"/>
                  </and>
                </condition>
              </target>
            </configuration>
          </execution>
          <execution>
            <id>stored-jar</id>
            <phase>package</phase>
            <goals><goal>run</goal></goals>
            <configuration>
              <target>
                <unzip src="${project.build.directory}/rt.jar" dest="${project.build.directory}/rt-jar"/>
                <delete file="${project.build.directory}/rt.jar"/>
                <jar destfile="${project.build.directory}/rt.jar" compress="false" filesonly="true"
                     manifest="${project.build.directory}/rt-jar/META-INF/MANIFEST.MF">
                  <fileset dir="${project.build.directory}/rt-jar" excludes="META-INF/MANIFEST.MF"/>
                </jar>
                <delete dir="${project.build.directory}/rt-jar"/>
              </target>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
  <profiles>
    <!-- The installable rt: `mvn -B -Pdist package` writes target/rt-VERSION.tar.gz (src/dist/assembly.xml):
         bin/rt (the launcher, src/dist/bin/rt), lib/rt.jar, share/man/man1/rt.1 and
         share/bash-completion/completions/rt, both made here from rt's own command line
         (src/dist/java/rt/cli/DistDocs.java: picocli-codegen's man-page generator, picocli's
         AutoComplete; asciidoctor turns the page into troff), the README and the LICENSE.
         `mvn -B -Pdist verify` then runs the *IT tests (failsafe) on the unpacked archive. -->
    <profile>
      <id>dist</id>
      <dependencies>
        <dependency>
          <groupId>info.picocli</groupId>
          <artifactId>picocli-codegen</artifactId>
          <version>${picocli.version}</version>
          <scope>test</scope>
        </dependency>
      </dependencies>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>build-helper-maven-plugin</artifactId>
            <version>3.6.0</version>
            <executions>
              <execution>
                <id>add-dist-source</id>
                <phase>generate-test-sources</phase>
                <goals><goal>add-test-source</goal></goals>
                <configuration>
                  <sources><source>src/dist/java</source></sources>
                </configuration>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <version>3.5.0</version>
            <executions>
              <execution>
                <id>man-and-completion</id>
                <phase>prepare-package</phase>
                <goals><goal>java</goal></goals>
                <configuration>
                  <mainClass>rt.cli.DistDocs</mainClass>
                  <classpathScope>test</classpathScope>
                  <arguments>
                    <argument>${project.build.directory}/dist/man-parts</argument>
                    <argument>${project.build.directory}/dist/completion/rt</argument>
                  </arguments>
                </configuration>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <groupId>org.asciidoctor</groupId>
            <artifactId>asciidoctor-maven-plugin</artifactId>
            <version>3.1.1</version>
            <executions>
              <execution>
                <id>man</id>
                <phase>prepare-package</phase>
                <goals><goal>process-asciidoc</goal></goals>
                <configuration>
                  <sourceDirectory>src/dist/man</sourceDirectory>
                  <outputDirectory>${project.build.directory}/dist/man</outputDirectory>
                  <backend>manpage</backend>
                  <attributes>
                    <parts>${project.build.directory}/dist/man-parts</parts>
                    <rt-version>${project.version}</rt-version>
                  </attributes>
                </configuration>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-assembly-plugin</artifactId>
            <version>3.7.1</version>
            <executions>
              <execution>
                <id>dist</id>
                <phase>package</phase>
                <goals><goal>single</goal></goals>
                <configuration>
                  <descriptors><descriptor>src/dist/assembly.xml</descriptor></descriptors>
                  <finalName>rt-${project.version}</finalName>
                  <appendAssemblyId>false</appendAssemblyId>
                  <tarLongFileMode>posix</tarLongFileMode>
                </configuration>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-failsafe-plugin</artifactId>
            <version>3.5.2</version>
            <executions>
              <execution>
                <goals>
                  <goal>integration-test</goal>
                  <goal>verify</goal>
                </goals>
              </execution>
            </executions>
            <configuration>
              <systemPropertyVariables>
                <rt.dist.archive>${project.build.directory}/rt-${project.version}.tar.gz</rt.dist.archive>
                <rt.dist.jar>${project.build.directory}/rt.jar</rt.dist.jar>
              </systemPropertyVariables>
            </configuration>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!-- Every benchmark lives under bench/ (bench/README.md); its Java sources (bench/java: JMH
         kernels, the accuracy benchmark) are compiled only with this profile, so `mvn test` and
         rt.jar never see them. bench/run-jmh.sh and bench/accuracy.sh build and run them. -->
    <profile>
      <id>bench</id>
      <properties>
        <jmh.version>1.37</jmh.version>
      </properties>
      <dependencies>
        <dependency>
          <groupId>org.openjdk.jmh</groupId>
          <artifactId>jmh-core</artifactId>
          <version>${jmh.version}</version>
        </dependency>
        <dependency>
          <groupId>org.openjdk.jmh</groupId>
          <artifactId>jmh-generator-annprocess</artifactId>
          <version>${jmh.version}</version>
          <scope>provided</scope>
        </dependency>
        <!-- plots of the accuracy benchmark -->
        <dependency>
          <groupId>org.knowm.xchart</groupId>
          <artifactId>xchart</artifactId>
          <version>${xchart.version}</version>
        </dependency>
      </dependencies>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>build-helper-maven-plugin</artifactId>
            <version>3.6.0</version>
            <executions>
              <execution>
                <id>add-bench-source</id>
                <phase>generate-sources</phase>
                <goals><goal>add-source</goal></goals>
                <configuration>
                  <sources><source>bench/java</source></sources>
                </configuration>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-compiler-plugin</artifactId>
            <version>3.13.0</version>
            <configuration>
              <annotationProcessorPaths>
                <path>
                  <groupId>org.openjdk.jmh</groupId>
                  <artifactId>jmh-generator-annprocess</artifactId>
                  <version>${jmh.version}</version>
                </path>
              </annotationProcessorPaths>
            </configuration>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
