// The chapter's two HLSL pixel shaders (docs/chapter-errata.md says which text), ported to GLSL
// literally: only what stops them compiling is fixed, each fix marked "onlab:". Their mistakes
// against the paper are kept on purpose and measured in docs/chapter-errata.md.
// Mirrored in app/brdf/oren_nayar.h (chapter_full, chapter_simple).

// psOrenNayarComplex. onlab: the HLSL reads n, l, v, fRoughness and cDiffuse from its inputs
// and constants; here they are arguments, cDiffuse being the chapter's "rho/pi".
vec3 chapter_full(vec3 n, vec3 l, vec3 v, float fRoughness, vec3 rho)
{
    const float PI = 3.14159f;
    vec3 cDiffuse = rho / 3.14159265358979323846;
    // Compute the other aliases
    float alpha = max( acos( dot( v, n ) ), acos( dot( l, n ) ) );
    float beta  = min( acos( dot( v, n ) ), acos( dot( l, n ) ) );
    float gamma = dot( v - n * dot( v, n ), l - n * dot( l, n ) );
    float rough_sq = fRoughness * fRoughness;
    float C1 = 1.0f - 0.5f * ( rough_sq / ( rough_sq + 0.33f ) );
    float C2 = 0.45f * ( rough_sq / ( rough_sq + 0.09 ) );
    if( gamma >= 0 )
    {
        C2 *= sin( alpha );
    }
    else
    {
        C2 *= ( sin( alpha ) - pow( (2 * beta) / PI, 3 ) );
    }
    float C3 = (1.0f / 8.0f) ;
    C3 *= ( rough_sq / ( rough_sq + 0.09f ) );
    C3 *= pow( ( 4.0f * alpha * beta ) / (PI * PI), 2 );
    float A = gamma * C2 * tan( beta );
    float B = (1 - abs( gamma )) * C3 * tan( (alpha + beta) / 2.0f );
    vec3 final = cDiffuse * max( 0.0f, dot( n, l ) ) * ( C1 + A + B );
    return final;
}

// psOrenNayarSimple. onlab: `uniform bool UseLookUpTexture` and the texture are arguments.
vec3 chapter_simple_switch(vec3 n, vec3 l, vec3 v, float fRoughness, vec3 rho,
                           bool UseLookUpTexture, sampler2D texSinTanLookup)
{
    vec3 cDiffuse = rho / 3.14159265358979323846;
    // Compute the other aliases
    float gamma = dot
    (
        v - n * dot( v, n ),
        l - n * dot( l, n )
    );
    float rough_sq = fRoughness * fRoughness;
    float A = 1.0f - 0.5f * (rough_sq / (rough_sq + 0.57f));
    float B = 0.45f * (rough_sq / (rough_sq + 0.09));
    float C;
    if( UseLookUpTexture )
    {
        // onlab: VdotN and LdotN are used but never declared in the chapter.
        float VdotN = dot( v, n );
        float LdotN = dot( l, n );
        // The two dot-products will be in the range of
        // 0.0 to 1.0 which is perfect for a texture lookup:
        // onlab: the chapter declares `float tc = float2(...)`.
        vec2 tc = vec2
        (
            (VdotN + 1.0f) / 2.0f,
            (LdotN + 1.0f) / 2.0f
        );
        C = texture( texSinTanLookup, tc ).r;
    }
    else
    {
        float alpha = max( acos( dot( v, n ) ), acos( dot( l, n ) ) );
        float beta  = min( acos( dot( v, n ) ), acos( dot( l, n ) ) );
        C = sin(alpha) * tan(beta);
    }
    vec3 final = vec3(A + B * max( 0.0f, gamma ) * C);
    return cDiffuse * max( 0.0f, dot( n, l ) ) * final;
}
