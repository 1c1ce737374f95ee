// MathJax 2.7 configuration for the ipclab site, installed as config/local/ipclab.js by docs_build/hooks.py.
// The jupyter-server-mathjax package ships the STIX-Web fonts only, so the HTML-CSS output is told to use them.
MathJax.Hub.Config({
  tex2jax: {
    inlineMath: [["$", "$"], ["\\(", "\\)"]],
    displayMath: [["$$", "$$"], ["\\[", "\\]"]],
    processEscapes: true,
    processEnvironments: true
  },
  "HTML-CSS": {
    availableFonts: ["STIX-Web"],
    preferredFont: "STIX-Web",
    webFont: "STIX-Web",
    imageFont: null,
    // MathJax's default rule points a placeholder font at about:blank, which the browser reports as an error.
    styles: { "@font-face": { "font-family": "MathJax_Blank", src: "local('MathJax_Blank')" } }
  },
  // The MathML output's web fonts (MathJax_Caligraphic, _AMS, _Script, _Fraktur) are not in the package either:
  // point those rules at local fonts so no request fails; the browser's own math font is used instead.
  NativeMML: {
    styles: {
      "@font-face /*1*/": { "font-family": "MathJax_Caligraphic-WEB", src: "local('MathJax_Caligraphic')" },
      "@font-face /*2*/": { "font-family": "MathJax_Caligraphic-WEB", src: "local('MathJax_Caligraphic')" },
      "@font-face /*3*/": { "font-family": "MathJax_AMS-WEB", src: "local('MathJax_AMS')" },
      "@font-face /*4*/": { "font-family": "MathJax_Script-WEB", src: "local('MathJax_Script')" },
      "@font-face /*5*/": { "font-family": "MathJax_Fraktur-WEB", src: "local('MathJax_Fraktur')" },
      "@font-face /*6*/": { "font-family": "MathJax_Fraktur-WEB", src: "local('MathJax_Fraktur')" }
    }
  },
  messageStyle: "none",
  showMathMenu: false
});
MathJax.Ajax.loadComplete("[MathJax]/config/local/ipclab.js");
