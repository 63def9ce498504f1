package org.robograph.systest.web;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayInputStream;
import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.time.Duration;
import java.util.Optional;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.openqa.selenium.By;
import org.openqa.selenium.JavascriptExecutor;
import org.openqa.selenium.OutputType;
import org.openqa.selenium.TakesScreenshot;
import org.openqa.selenium.WebDriver;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.chrome.ChromeDriver;
import org.openqa.selenium.chrome.ChromeDriverService;
import org.openqa.selenium.chrome.ChromeOptions;
import org.openqa.selenium.support.ui.ExpectedConditions;
import org.openqa.selenium.support.ui.WebDriverWait;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.broker.acl.AclPolicy;
import org.robograph.jipc.broker.acl.TokenHasher;
import org.robograph.jipc.web.WebConfig;
import org.robograph.jipc.web.WebGateway;
import org.robograph.nets.library.NetLibrary;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.run.SimulatedSystem;
import org.robograph.sim.world.World;
import org.robograph.sim.world.WorldReader;

/**
 * The web monitor in headless Debian chromium against a real broker with an ACL and its web gateway, and the
 * simulated robot r1 (office world, its agent with dispatcher {@code r1/dispatch}, every module over a socket).
 */
@Tag("socket")
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class WebMonitorSystemTest {
    static final Path CHROMIUM = Path.of("/usr/bin/chromium");
    static final Path CHROMEDRIVER = Path.of("/usr/bin/chromedriver");
    static final String ROBOT_TOKEN = "robot-secret";
    static final String VIEWER_TOKEN = "viewer-secret";
    static final String OPERATOR_TOKEN = "operator-secret";
    static final Duration WAIT = Duration.ofSeconds(20);

    static Path dir;
    static BrokerConfig brokerConfig;
    static WebConfig webConfig;
    static BrokerServer broker;
    static WebGateway web;
    static SimulatedSystem system;
    static WebDriver driver;
    static String url;

    @BeforeAll
    static void start() throws Exception {
        assertThat(Files.isExecutable(CHROMIUM) && Files.isExecutable(CHROMEDRIVER))
                .as("the browser tests need Debian's chromium and chromium-driver at %s and %s (./robograph test "
                        + "installs them: apt-get install chromium chromium-driver)", CHROMIUM, CHROMEDRIVER)
                .isTrue();
        dir = Files.createTempDirectory("web-monitor");
        Path nets = Files.createDirectories(dir.resolve("nets"));
        NetLibrary library = NetLibrary.builtIn();
        for (String name : library.names()) {
            Files.writeString(nets.resolve(name + ".net.xml"), library.xml(name).orElseThrow());
        }
        Path world = dir.resolve("office.yaml");
        try (var in = WebMonitorSystemTest.class.getClassLoader().getResourceAsStream("worlds/office.yaml")) {
            Files.copy(in, world, StandardCopyOption.REPLACE_EXISTING);
        }
        String acl = "users:\n"
                + "  - {user: viewer, name: \"web/*\", token: \"" + TokenHasher.hash(VIEWER_TOKEN, 1000) + "\", roles: [viewer]}\n"
                + "  - {user: operator, name: \"ops/*\", token: \"" + TokenHasher.hash(OPERATOR_TOKEN, 1000)
                + "\", roles: [viewer, operator]}\n"
                + "  - {user: robot-r1, name: \"r1/*\", token: \"" + TokenHasher.hash(ROBOT_TOKEN, 1000) + "\", roles: [robot]}\n"
                + "roles:\n"
                + "  robot: {publish: [{type: \"*\"}], subscribe: [{type: \"*\"}], query: [{type: \"*\"}], define: [\"*\"]}\n"
                + "  viewer:\n"
                + "    subscribe: [{type: robot_pose}, {type: Petri_Net_Status}, {type: End_Petri_Net}, {type: intrusion_alarm}]\n"
                + "    query: [{type: Petri_Net_Snapshot}, {type: Petri_Net_Definition}]\n"
                + "  operator:\n"
                + "    publish: [{type: Run_Petri_Net}, {type: Cancel_Petri_Net}]\n"
                + "    subscribe: [{type: Petri_Net_Accepted}, {type: Petri_Net_Rejected}]\n";
        brokerConfig = BrokerConfig.builder().port(0).bind("127.0.0.1")
                .acl(AclPolicy.load(new ByteArrayInputStream(acl.getBytes(StandardCharsets.UTF_8)), "web test acl")).build();
        broker = BrokerServer.start(brokerConfig);
        web = WebGateway.start(broker, WebConfig.of(0).withWorld(world).withNets(nets));
        // later restarts reuse the ports the first start picked
        brokerConfig = BrokerConfig.builder().port(broker.port()).bind("127.0.0.1").acl(brokerConfig.acl().get()).build();
        webConfig = WebConfig.of(web.port()).withWorld(world).withNets(nets);
        World office = new WorldReader().readResource("worlds/office.yaml");
        system = SimulatedSystem.start(office, "r1", new Pose(4, 6, 0), 8, false,
                new LibraryNetSource(NetLibrary.builtIn()), "127.0.0.1", broker.port(), Optional.of(ROBOT_TOKEN));
        url = "http://127.0.0.1:" + web.port() + "/";
        driver = chromium(Files.createDirectories(dir.resolve("profile")));
    }

    /** Headless chromium through the Debian driver; Selenium Manager is never asked to download anything. */
    static WebDriver chromium(Path profile) {
        System.setProperty("webdriver.chrome.driver", CHROMEDRIVER.toString());
        System.setProperty("SE_OFFLINE", "true");
        ChromeOptions o = new ChromeOptions();
        o.setBinary(CHROMIUM.toFile());
        o.addArguments("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run",
                "--window-size=1400,1000", "--user-data-dir=" + profile);
        ChromeDriverService service = new ChromeDriverService.Builder()
                .usingDriverExecutable(new File(CHROMEDRIVER.toString())).usingAnyFreePort().build();
        return new ChromeDriver(service, o);
    }

    @AfterAll
    static void stop() throws Exception {
        try {
            if (driver != null) {
                driver.quit();
            }
        } finally {
            if (system != null) {
                system.close();
            }
            if (web != null) {
                web.close();
            }
            if (broker != null) {
                broker.close();
            }
        }
    }

    static WebDriverWait waiting() {
        return new WebDriverWait(driver, WAIT);
    }

    static void login(String name, String token) {
        driver.get(url);
        ((JavascriptExecutor) driver).executeScript("sessionStorage.clear()");
        driver.navigate().refresh();
        WebElement n = waiting().until(ExpectedConditions.visibilityOfElementLocated(By.id("login-name")));
        n.clear();
        n.sendKeys(name);
        driver.findElement(By.id("login-token")).sendKeys(token);
        driver.findElement(By.id("login-button")).click();
    }

    static void awaitConnected() {
        waiting().until(ExpectedConditions.textToBe(By.id("conn"), "connected"));
    }

    static double robotX() {
        return Double.parseDouble(waiting().until(ExpectedConditions.presenceOfElementLocated(
                By.cssSelector("[data-robot='r1']"))).getAttribute("data-x"));
    }

    @Test
    @Order(1)
    void badTokenIsRefusedWithAVisibleMessage() {
        login("web/mallory", "not-the-token");
        WebElement error = waiting().until(ExpectedConditions.visibilityOfElementLocated(By.id("login-error")));
        waiting().until(ExpectedConditions.textToBePresentInElement(error, "refused"));
        assertThat(error.getText()).contains("unauthorized");
        assertThat(driver.findElement(By.id("main")).isDisplayed()).isFalse();
        assertThat(driver.getCurrentUrl()).doesNotContain("not-the-token");
    }

    @Test
    @Order(2)
    void viewerSeesTheFleetButIsRefusedWhenForcingAStart() {
        login("web/vera", VIEWER_TOKEN);
        awaitConnected();
        assertThat(driver.findElement(By.id("role")).getText()).isEqualTo("viewer");
        assertThat(driver.findElement(By.id("user")).getText()).isEqualTo("viewer");
        waiting().until(ExpectedConditions.presenceOfElementLocated(By.cssSelector("#map .wall")));
        robotX();
        WebElement run = driver.findElement(By.id("run"));
        assertThat(run.isEnabled()).isFalse();
        waiting().until(ExpectedConditions.presenceOfElementLocated(By.cssSelector("#run-dispatcher option[value='r1/dispatch']")));
        driver.findElement(By.id("run-args")).sendKeys("x=18, y=6");
        ((JavascriptExecutor) driver).executeScript("document.getElementById('run').disabled = false");
        driver.findElement(By.id("run")).click();
        waiting().until(ExpectedConditions.textToBePresentInElementLocated(By.id("errors"), "forbidden"));
    }

    @Test
    @Order(3)
    void operatorStartsGoPointSeesTheRobotMoveAndTheMarkingAdvanceThenCancelsIt() throws Exception {
        login("ops/olga", OPERATOR_TOKEN);
        awaitConnected();
        assertThat(driver.findElement(By.id("role")).getText()).isEqualTo("viewer, operator");
        waiting().until(ExpectedConditions.presenceOfElementLocated(By.cssSelector("#run-dispatcher option[value='r1/dispatch']")));
        waiting().until(ExpectedConditions.presenceOfElementLocated(By.cssSelector("#run-net option[value='GO_POINT']")));
        new org.openqa.selenium.support.ui.Select(driver.findElement(By.id("run-net"))).selectByValue("GO_POINT");
        double x0 = robotX();
        driver.findElement(By.id("run-args")).sendKeys("x=18, y=6");
        driver.findElement(By.id("run")).click();
        String id = waiting().until(d -> {
            String v = d.findElement(By.id("run-note")).getAttribute("data-requested");
            return v == null || v.isEmpty() ? null : v;
        });
        By instance = By.cssSelector("[data-instance='" + id + "']");
        waiting().until(ExpectedConditions.presenceOfElementLocated(instance));
        // the marking advances from set_goal to go when the navigator's plan fires "path"
        waiting().until(ExpectedConditions.attributeToBe(instance, "data-marking", "go"));
        waiting().until(ExpectedConditions.presenceOfElementLocated(By.cssSelector(
                "[data-instance='" + id + "'] [data-transition='path'][data-fired='true']")));
        waiting().until(ExpectedConditions.presenceOfElementLocated(By.cssSelector(
                "[data-instance='" + id + "'] [data-place='go'][data-marked='true']")));
        waiting().until(d -> robotX() > x0 + 0.5);
        assertThat(driver.findElement(By.cssSelector("[data-robot='r1'] text")).getText()).contains("GO_POINT");
        Files.createDirectories(Path.of("target"));
        Files.write(Path.of("target", "web-monitor.png"), ((TakesScreenshot) driver).getScreenshotAs(OutputType.BYTES));
        driver.findElement(By.cssSelector("[data-instance='" + id + "'] button.cancel")).click();
        By endedRow = By.cssSelector("tr[data-ended='" + id + "']");
        waiting().until(ExpectedConditions.presenceOfElementLocated(endedRow));
        assertThat(driver.findElement(endedRow).getText()).contains("cancelled");
        assertThat(driver.findElements(instance)).isEmpty();
    }

    @Test
    @Order(4)
    void brokerRestartIsSurvivedAndThePageResyncs() throws Exception {
        login("web/rita", VIEWER_TOKEN);
        awaitConnected();
        waiting().until(ExpectedConditions.presenceOfElementLocated(By.cssSelector("[data-dispatcher='r1/dispatch']")));
        web.close();
        broker.close();
        waiting().until(ExpectedConditions.textToBe(By.id("conn"), "reconnecting…"));
        // a task that starts while the broker is down: the page can only learn of it by re-syncing; a patrol,
        // so that it is still running however long the page takes (a GO_POINT could end first)
        var dispatcher = system.agent().dispatcher();
        dispatcher.execute(() -> dispatcher.request("ops/olga", java.util.Map.of("net", "PATROL", "id", "outage",
                "args", java.util.Map.of("points", java.util.List.of(java.util.Map.of("x", 6.0, "y", 6.0),
                        java.util.Map.of("x", 4.0, "y", 6.0))))));
        broker = BrokerServer.start(brokerConfig);
        web = WebGateway.start(broker, webConfig);
        awaitConnected();
        int before = updates();
        waiting().until(d -> updates() > before + 3);
        assertThat(driver.findElements(By.cssSelector("[data-dispatcher='r1/dispatch']"))).hasSize(1);
        waiting().until(ExpectedConditions.presenceOfElementLocated(By.cssSelector("[data-instance='outage']")));
    }

    static int updates() {
        return Integer.parseInt(driver.findElement(By.cssSelector("[data-robot='r1']")).getAttribute("data-updates"));
    }
}
