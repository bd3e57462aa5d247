/* cageplan viewer: draws the scene documents of cageplan.view.scene_export with three.js (global THREE).
 *
 * window.cageplanMount(container, documents, options) builds one WebGL view in `container` and returns its API,
 * which is also window.cageplanView:
 *   ready      true once the first frame was rendered ("error" when WebGL is missing)
 *   setTime(t) show the animation at t in [0, 1] (0: the start, 1: the end of the escape path) and pause
 *   time()     the current t
 *   play(), pause(), playing()
 *   select(name), names, current()   the cage shown (the report embeds several)
 * The page's location hash may hold  t=0.5  (setTime),  cage=NAME  (select) and  ui=0  (hide the panels).
 * The document element mirrors the state for tools without a JS console: data-ready, data-time, data-cage,
 * data-resources (resource-timing entries: network or file loads the page made; a self-contained page makes none).
 */
(function () {
  "use strict";
  var LOOP_SECONDS = 6.0; // one pass along the path
  var HOLD_SECONDS = 1.0; // pause at the end before looping
  var REVISION = parseInt(THREE.REVISION, 10);
  // a script error anywhere on the page shows on the document element (for tools without a JS console)
  window.addEventListener("error", function (event) {
    document.documentElement.setAttribute("data-error", String(event.message || event));
  });
  var TubeGeometry = REVISION < 125 ? THREE.TubeBufferGeometry : THREE.TubeGeometry;

  function decode(text, type) {
    var bytes = atob(text), buffer = new ArrayBuffer(bytes.length), view = new Uint8Array(buffer);
    for (var i = 0; i < bytes.length; i++) view[i] = bytes.charCodeAt(i);
    if (type === "float32") return new Float32Array(buffer);
    if (type === "uint16") return new Uint16Array(buffer);
    return new Uint32Array(buffer);
  }

  function matrixOf(pose) {
    var m = new THREE.Matrix4();
    m.set.apply(m, pose); // row-major, as numpy writes it
    return m;
  }

  // a (x, y, z, qw, qx, qy, qz) state: position and THREE quaternion (x, y, z, w)
  function stateParts(s) {
    return [new THREE.Vector3(s[0], s[1], s[2]), new THREE.Quaternion(s[4], s[5], s[6], s[3]).normalize()];
  }

  // The path as OMPL interpolates it (lerp + slerp), timed by the certifier's motion bound |dp| + L * angle.
  function PathTimer(states, radius) {
    this.positions = [];
    this.quats = [];
    this.cost = [0];
    this.arc = [0];
    for (var i = 0; i < states.length; i++) {
      var parts = stateParts(states[i]);
      this.positions.push(parts[0]);
      this.quats.push(parts[1]);
      if (i > 0) {
        var dp = parts[0].distanceTo(this.positions[i - 1]);
        var dot = Math.min(1, Math.abs(parts[1].dot(this.quats[i - 1])));
        this.cost.push(this.cost[i - 1] + dp + radius * 2 * Math.acos(dot));
        this.arc.push(this.arc[i - 1] + dp);
      }
    }
    this.total = this.cost[this.cost.length - 1];
    this.length = this.arc[this.arc.length - 1];
  }
  PathTimer.prototype.at = function (t, position, quat) {
    var n = this.positions.length;
    if (n === 1 || this.total <= 0) {
      position.copy(this.positions[0]);
      quat.copy(this.quats[0]);
      return 0;
    }
    var c = Math.max(0, Math.min(1, t)) * this.total, i = 1;
    while (i < n - 1 && this.cost[i] < c) i++;
    var span = this.cost[i] - this.cost[i - 1], u = span > 0 ? (c - this.cost[i - 1]) / span : 1;
    position.copy(this.positions[i - 1]).lerp(this.positions[i], u);
    quat.copy(this.quats[i - 1]).slerp(this.quats[i], u);
    var arc = this.arc[i - 1] + u * (this.arc[i] - this.arc[i - 1]);
    return this.length > 0 ? arc / this.length : 0; // fraction of the trail travelled
  };

  // the polyline of the object's centre, parametrised by arc length (for the trail tube)
  class Polyline extends THREE.Curve {
    constructor(points) {
      super();
      this.points = points;
      this.lengths = [0];
      for (var i = 1; i < points.length; i++) this.lengths.push(this.lengths[i - 1] + points[i].distanceTo(points[i - 1]));
    }
    getPoint(u, target) {
      target = target || new THREE.Vector3();
      var total = this.lengths[this.lengths.length - 1], s = Math.max(0, Math.min(1, u)) * total, i = 1;
      while (i < this.points.length - 1 && this.lengths[i] < s) i++;
      var span = this.lengths[i] - this.lengths[i - 1], f = span > 0 ? (s - this.lengths[i - 1]) / span : 0;
      return target.copy(this.points[i - 1]).lerp(this.points[i], f);
    }
  }

  function geometryOf(body) {
    var geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.BufferAttribute(decode(body.vertices, "float32"), 3));
    geometry.setIndex(new THREE.BufferAttribute(decode(body.faces, body.index_type), 1));
    geometry.computeVertexNormals();
    return geometry;
  }

  function parseHash() {
    var out = {};
    (window.location.hash || "").replace(/^#/, "").split("&").forEach(function (part) {
      if (!part) return;
      var k = part.indexOf("=");
      var key = decodeURIComponent(k < 0 ? part : part.slice(0, k));
      out[key] = k < 0 ? "" : decodeURIComponent(part.slice(k + 1));
    });
    return out;
  }

  function element(tag, className, text) {
    var node = document.createElement(tag);
    if (className) node.className = className;
    if (text !== undefined) node.textContent = text;
    return node;
  }

  function mount(container, documents, options) {
    options = options || {};
    var root = document.documentElement;
    var api = { ready: false, names: documents.map(function (d) { return d.cage; }) };
    window.cageplanView = api;
    var hash = parseHash();
    var showUi = hash.ui !== "0";
    container.classList.add("cp-viewer");

    var panel = element("div", "cp-panel"), controls = element("div", "cp-controls");
    var button = element("button", "cp-play", "pause"), slider = element("input", "cp-slider"), label = element("span", "cp-label");
    slider.type = "range";
    slider.min = "0";
    slider.max = "1000";
    slider.value = "0";
    controls.appendChild(button);
    controls.appendChild(slider);
    controls.appendChild(label);
    if (!showUi) {
      panel.style.display = "none";
      controls.style.display = "none";
    }

    var renderer;
    try {
      renderer = new THREE.WebGLRenderer({ antialias: true });
    } catch (err) {
      renderer = null;
    }
    if (!renderer || !renderer.getContext()) {
      var failure = element("div", "cp-error", "This view needs WebGL, which this browser does not provide.");
      container.appendChild(failure);
      api.ready = "error";
      root.setAttribute("data-ready", "error");
      return api;
    }
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(0xffffff, 1);
    container.appendChild(renderer.domElement);
    container.appendChild(panel);
    container.appendChild(controls);

    var camera = new THREE.PerspectiveCamera(35, 1, 0.001, 1000);
    camera.up.set(0, 0, 1); // configs are z-up (tables lie in xy)
    var light = new THREE.DirectionalLight(0xffffff, 0.8);
    var rig = { target: new THREE.Vector3(), distance: 1, azimuth: -1.0, elevation: 0.42 };
    var state = null; // what the current document built
    var time = 0, playing = true, clockStart = null, dirty = true;

    function placeCamera() {
      var ce = Math.cos(rig.elevation);
      camera.position.set(
        rig.target.x + rig.distance * ce * Math.cos(rig.azimuth),
        rig.target.y + rig.distance * ce * Math.sin(rig.azimuth),
        rig.target.z + rig.distance * Math.sin(rig.elevation)
      );
      camera.lookAt(rig.target);
      light.position.copy(camera.position);
      dirty = true;
    }

    function frameView(doc) {
      var radius = Math.max(doc.view.radius, 1e-9);
      rig.target.fromArray(doc.view.target);
      rig.distance = (1.0 * radius) / Math.sin((camera.fov * Math.PI) / 360);
      rig.azimuth = -1.0;
      rig.elevation = 0.42;
      camera.near = rig.distance / 200;
      camera.far = rig.distance * 200;
      camera.updateProjectionMatrix();
      placeCamera();
      if (!showUi) return;
      // lift the target a little: the scene sits lower, clear of the text panel at the top
      camera.updateMatrixWorld();
      var up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
      rig.target.addScaledVector(up, 0.12 * rig.distance * Math.tan((camera.fov * Math.PI) / 360));
      placeCamera();
    }

    function dispose() {
      if (!state) return;
      state.scene.traverse(function (node) {
        if (node.geometry) node.geometry.dispose();
        if (node.material) node.material.dispose();
      });
      state = null;
    }

    function build(doc) {
      dispose();
      var scene = new THREE.Scene();
      scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8a8a, 0.55));
      scene.add(light);
      var colours = doc.colours, objectMesh = null, ghost = null;
      doc.bodies.forEach(function (body) {
        var geometry = geometryOf(body), material;
        if (body.role === "object") {
          material = new THREE.MeshPhongMaterial({ color: colours.object, shininess: 30 });
          objectMesh = new THREE.Mesh(geometry, material);
          objectMesh.matrixAutoUpdate = false;
          objectMesh.matrix.copy(matrixOf(body.pose));
          scene.add(objectMesh);
          // the start, as a faint ghost that stays while the object moves away
          ghost = new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({
            color: colours.object, transparent: true, opacity: 0.18, depthWrite: false
          }));
          ghost.matrixAutoUpdate = false;
          ghost.matrix.copy(matrixOf(body.pose));
          ghost.renderOrder = 2;
          scene.add(ghost);
          return;
        }
        var colour = body.role === "effector" ? colours.effector : colours.environment;
        if (body.see_through) {
          // faint faces and drawn edges: palms, plates and tables must not hide what they hold
          material = new THREE.MeshPhongMaterial({
            color: colour, transparent: true, opacity: body.role === "effector" ? 0.3 : 0.16, depthWrite: false,
            side: THREE.DoubleSide
          });
        } else {
          material = new THREE.MeshPhongMaterial({ color: colour, shininess: 40 });
        }
        var mesh = new THREE.Mesh(geometry, material);
        mesh.matrixAutoUpdate = false;
        mesh.matrix.copy(matrixOf(body.pose));
        mesh.renderOrder = body.see_through ? 1 : 0;
        scene.add(mesh);
        if (body.see_through) {
          var edges = new THREE.LineSegments(
            new THREE.EdgesGeometry(geometry, 25),
            new THREE.LineBasicMaterial({
              color: body.role === "effector" ? colours.effector : 0x777777, transparent: true, opacity: 0.8
            })
          );
          edges.matrixAutoUpdate = false;
          edges.matrix.copy(mesh.matrix);
          scene.add(edges);
        }
      });
      var timer = doc.path.length ? new PathTimer(doc.path, doc.radius) : null;
      var trail = null, travelled = null, segments = 0, radial = 8;
      if (timer && timer.length > 0) {
        var curve = new Polyline(timer.positions);
        segments = Math.min(1200, Math.max(64, 16 * timer.positions.length));
        var thickness = Math.max(doc.radius * 0.06, doc.view.radius * 0.004);
        var tube = new TubeGeometry(curve, segments, thickness, radial, false);
        trail = new THREE.Mesh(tube, new THREE.MeshBasicMaterial({
          color: colours.path, transparent: true, opacity: 0.3, depthWrite: false
        }));
        trail.renderOrder = 3;
        travelled = new THREE.Mesh(tube, new THREE.MeshPhongMaterial({ color: colours.path, shininess: 10 }));
        scene.add(trail);
        scene.add(travelled);
      }
      state = {
        doc: doc, scene: scene, object: objectMesh, ghost: ghost, timer: timer, travelled: travelled,
        segments: segments, radial: radial, position: new THREE.Vector3(), quat: new THREE.Quaternion(),
        unit: new THREE.Vector3(1, 1, 1)
      };
      fillPanel(doc);
      frameView(doc);
      button.disabled = slider.disabled = !timer || timer.total <= 0;
      playing = !button.disabled; // a newly shown cage plays its escape; setTime pauses it
      clockStart = null;
      time = 0;
      root.setAttribute("data-cage", doc.cage);
      apply();
    }

    function fillPanel(doc) {
      panel.innerHTML = "";
      var title = element("h2", "cp-title", doc.title);
      title.title = "click to fold or unfold this panel";
      title.addEventListener("click", function () { panel.classList.toggle("cp-folded"); });
      panel.appendChild(title);
      doc.lines.forEach(function (line) { panel.appendChild(element("div", "cp-line", line)); });
      doc.notes.forEach(function (note) { panel.appendChild(element("div", "cp-note", note)); });
      var legend = element("div", "cp-legend");
      [["object", "object (start: faint)"], ["effector", "effectors"], ["environment", "environment"], ["path", "escape path of the centre"]]
        .forEach(function (entry) {
          if (entry[0] === "path" && !doc.path.length) return;
          var item = element("span", "cp-key"), swatch = element("i", "cp-swatch");
          swatch.style.background = doc.colours[entry[0]];
          item.appendChild(swatch);
          item.appendChild(document.createTextNode(entry[1]));
          legend.appendChild(item);
        });
      panel.appendChild(legend);
      panel.appendChild(element("div", "cp-help", "drag: turn · shift/right-drag: pan · wheel: zoom · double-click: reset"));
    }

    // pose the object at the current time and show the trail travelled so far
    function apply() {
      if (!state) return;
      var timer = state.timer, travelledFraction = 0;
      if (timer && state.object) {
        travelledFraction = timer.at(time, state.position, state.quat);
        state.object.matrix.compose(state.position, state.quat, state.unit);
        if (state.travelled) {
          var count = Math.round(travelledFraction * state.segments) * state.radial * 6;
          state.travelled.geometry.setDrawRange(0, count);
          state.travelled.visible = count > 0;
        }
      }
      slider.value = String(Math.round(time * 1000));
      var length = timer ? timer.length : 0;
      label.textContent = timer
        ? "t = " + time.toFixed(2) + " · centre travelled " + (length * travelledFraction).toPrecision(3) + " of " +
          length.toPrecision(3) + " " + state.doc.units
        : "no escape path";
      button.textContent = playing ? "pause" : "play";
      root.setAttribute("data-time", time.toFixed(4));
      dirty = true;
    }

    function resize() {
      var width = container.clientWidth || window.innerWidth, height = container.clientHeight || window.innerHeight;
      renderer.setSize(width, height);
      camera.aspect = width / Math.max(1, height);
      camera.updateProjectionMatrix();
      dirty = true;
    }

    function loop(now) {
      window.requestAnimationFrame(loop);
      if (playing && state && state.timer && state.timer.total > 0) {
        if (clockStart === null) clockStart = now - time * LOOP_SECONDS * 1000;
        var phase = ((now - clockStart) / 1000) % (LOOP_SECONDS + HOLD_SECONDS);
        time = Math.min(1, phase / LOOP_SECONDS);
        apply();
      }
      if (dirty && state) {
        renderer.render(state.scene, camera);
        dirty = false;
        if (api.ready !== true) {
          api.ready = true;
          root.setAttribute("data-ready", "true");
        }
        if (window.performance && performance.getEntriesByType) {
          root.setAttribute("data-resources", String(performance.getEntriesByType("resource").length));
        }
      }
    }

    // -- camera: turn about the target (z up), pan, zoom ------------------------------------------------------
    var drag = null;
    renderer.domElement.addEventListener("contextmenu", function (e) { e.preventDefault(); });
    renderer.domElement.addEventListener("pointerdown", function (e) {
      drag = { x: e.clientX, y: e.clientY, pan: e.button === 2 || e.shiftKey };
      renderer.domElement.setPointerCapture(e.pointerId);
    });
    renderer.domElement.addEventListener("pointermove", function (e) {
      if (!drag) return;
      var dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      drag.x = e.clientX;
      drag.y = e.clientY;
      if (drag.pan) {
        var scale = (2 * rig.distance * Math.tan((camera.fov * Math.PI) / 360)) / Math.max(1, renderer.domElement.clientHeight);
        var right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
        var up = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
        rig.target.addScaledVector(right, -dx * scale).addScaledVector(up, dy * scale);
      } else {
        rig.azimuth -= dx * 0.008;
        rig.elevation = Math.max(-1.55, Math.min(1.55, rig.elevation + dy * 0.008));
      }
      placeCamera();
    });
    renderer.domElement.addEventListener("pointerup", function () { drag = null; });
    renderer.domElement.addEventListener("wheel", function (e) {
      e.preventDefault();
      rig.distance *= Math.exp(e.deltaY * 0.001);
      placeCamera();
    }, { passive: false });
    renderer.domElement.addEventListener("dblclick", function () { if (state) frameView(state.doc); });

    button.addEventListener("click", function () { if (playing) api.pause(); else api.play(); });
    slider.addEventListener("input", function () { api.setTime(Number(slider.value) / 1000); });
    window.addEventListener("resize", resize);

    api.setTime = function (t) {
      playing = false;
      clockStart = null;
      time = Math.max(0, Math.min(1, Number(t) || 0));
      apply();
      return time;
    };
    api.time = function () { return time; };
    api.play = function () { playing = true; clockStart = null; apply(); };
    api.pause = function () { playing = false; clockStart = null; apply(); };
    api.playing = function () { return playing; };
    api.current = function () { return state ? state.doc.cage : null; };
    api.select = function (name) {
      for (var i = 0; i < documents.length; i++) {
        if (documents[i].cage === name) {
          build(documents[i]);
          if (options.onSelect) options.onSelect(name);
          return true;
        }
      }
      return false;
    };

    resize();
    var first = hash.cage !== undefined && api.names.indexOf(hash.cage) >= 0 ? hash.cage : options.initial || api.names[0];
    api.select(first);
    if (hash.t !== undefined) api.setTime(parseFloat(hash.t));
    window.requestAnimationFrame(loop);
    return api;
  }

  window.cageplanMount = mount;
})();
